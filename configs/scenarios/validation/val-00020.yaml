format: fisra-scenario/1
name: val-00020
description: 'generated: crossing, radar vs adsb-out, conflict'
duration_s: 107.4
aircraft:
- id: uav1
  start:
    north_m: -1161.72
    east_m: -139.69
    alt_m: 148.25
    airspeed_mps: 22.02
    heading_deg: 6.857
  target:
    north_m: 1599.06
    east_m: 192.28
    alt_m: 148.25
  sensors:
  - radar
- id: uav2
  start:
    north_m: -3.6
    east_m: -1551.75
    alt_m: 143.58
    airspeed_mps: 28.611
    heading_deg: 92.779
  target:
    north_m: -168.64
    east_m: 1848.75
    alt_m: 143.58
  sensors:
  - radar
  - adsb
  avoidance: false
