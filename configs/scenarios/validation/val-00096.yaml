format: fisra-scenario/1
name: val-00096
description: 'generated: vertical, noncooperative, conflict'
duration_s: 95.6
aircraft:
- id: uav1
  start:
    north_m: 866.12
    east_m: 499.92
    alt_m: 215.54
    airspeed_mps: 22.48
    heading_deg: 209.993
  target:
    north_m: -1434.23
    east_m: -827.83
    alt_m: 215.54
  sensors:
  - radar
- id: uav2
  start:
    north_m: -1141.88
    east_m: 396.62
    alt_m: 309.67
    airspeed_mps: 28.099
    heading_deg: 343.27
  target:
    north_m: 1451.1
    east_m: -382.77
    alt_m: 143.46
  climb_max_mps: 1.802
  sensors:
  - radar
  avoidance: false
  adsb_out: false
