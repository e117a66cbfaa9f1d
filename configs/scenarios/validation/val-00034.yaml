format: fisra-scenario/1
name: val-00034
description: 'generated: converging, radar+adsb vs adsb-out, conflict'
duration_s: 98.2
aircraft:
- id: uav1
  start:
    north_m: 132.18
    east_m: -1209.95
    alt_m: 128.9
    airspeed_mps: 27.604
    heading_deg: 97.15
  target:
    north_m: -214.94
    east_m: 1557.15
    alt_m: 128.9
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 2224.86
    east_m: -536.12
    alt_m: 147.42
    airspeed_mps: 53.099
    heading_deg: 166.406
  target:
    north_m: -1320.33
    east_m: 321.16
    alt_m: 147.42
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: -25.41
    east_m: 1092.47
    alt_m: 123.78
    airspeed_mps: 23.529
    heading_deg: 270.55
  target:
    north_m: 2.42
    east_m: -1804.68
    alt_m: 123.78
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav4
  start:
    north_m: -986.12
    east_m: 227.43
    alt_m: 122.6
    airspeed_mps: 21.299
    heading_deg: 346.979
  target:
    north_m: 1717.15
    east_m: -397.7
    alt_m: 122.6
  sensors:
  - radar
  - adsb
  avoidance: false
