format: fisra-scenario/1
name: val-00016
description: 'generated: crossing, cooperative, conflict'
duration_s: 86.1
aircraft:
- id: uav1
  start:
    north_m: -1046.09
    east_m: -174.78
    alt_m: 219.67
    airspeed_mps: 29.192
    heading_deg: 9.486
  target:
    north_m: 1622.66
    east_m: 271.12
    alt_m: 219.67
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 406.94
    east_m: -746.77
    alt_m: 206.84
    airspeed_mps: 22.24
    heading_deg: 121.767
  target:
    north_m: -663.05
    east_m: 981.17
    alt_m: 206.84
  sensors:
  - radar
  - adsb
