format: fisra-scenario/1
name: mix-00063
description: 'generated: vertical, radar+adsb vs dark, conflict'
duration_s: 107.0
aircraft:
- id: uav1
  start:
    north_m: 855.47
    east_m: -999.86
    alt_m: 196.15
    airspeed_mps: 25.086
    heading_deg: 130.55
  target:
    north_m: -1284.87
    east_m: 1501.75
    alt_m: 196.15
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -760.57
    east_m: 884.24
    alt_m: 319.44
    airspeed_mps: 22.043
    heading_deg: 314.305
  target:
    north_m: 1203.55
    east_m: -1128.1
    alt_m: 135.87
  climb_max_mps: 1.507
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
