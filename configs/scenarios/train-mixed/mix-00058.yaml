format: fisra-scenario/1
name: mix-00058
description: 'generated: vertical, adsb vs adsb-out, conflict'
duration_s: 102.8
aircraft:
- id: uav1
  start:
    north_m: 1117.16
    east_m: 224.91
    alt_m: 195.59
    airspeed_mps: 23.518
    heading_deg: 191.383
  target:
    north_m: -1452.35
    east_m: -292.4
    alt_m: 195.59
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 833.74
    east_m: 801.41
    alt_m: 60.0
    airspeed_mps: 24.972
    heading_deg: 223.963
  target:
    north_m: -771.18
    east_m: -746.48
    alt_m: 297.26
  climb_max_mps: 2.542
  sensors:
  - radar
  - adsb
  avoidance: false
