format: fisra-scenario/1
name: val-00082
description: 'generated: vertical, adsb vs adsb-out, conflict'
duration_s: 101.0
aircraft:
- id: uav1
  start:
    north_m: 1203.95
    east_m: 456.64
    alt_m: 138.3
    airspeed_mps: 29.272
    heading_deg: 200.771
  target:
    north_m: -1202.57
    east_m: -456.11
    alt_m: 138.3
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -2399.7
    east_m: -718.66
    alt_m: 324.05
    airspeed_mps: 59.852
    heading_deg: 17.941
  target:
    north_m: 1065.58
    east_m: 403.3
    alt_m: 60.0
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 3.052
  sensors:
  - radar
  - adsb
  avoidance: false
