format: fisra-scenario/1
name: val-00074
description: 'generated: converging, cooperative, conflict'
duration_s: 98.0
aircraft:
- id: uav1
  start:
    north_m: 1069.47
    east_m: 7.4
    alt_m: 149.63
    airspeed_mps: 24.64
    heading_deg: 180.376
  target:
    north_m: -1177.89
    east_m: -7.35
    alt_m: 149.63
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -264.07
    east_m: 1198.99
    alt_m: 160.28
    airspeed_mps: 29.702
    heading_deg: 282.414
  target:
    north_m: 251.43
    east_m: -1142.79
    alt_m: 160.28
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: -1098.78
    east_m: -96.59
    alt_m: 149.89
    airspeed_mps: 24.031
    heading_deg: 5.279
  target:
    north_m: 1751.26
    east_m: 166.76
    alt_m: 149.89
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: -22.98
    east_m: -1104.43
    alt_m: 162.75
    airspeed_mps: 23.706
    heading_deg: 88.779
  target:
    north_m: 40.4
    east_m: 1868.87
    alt_m: 162.75
  sensors:
  - radar
  - adsb
