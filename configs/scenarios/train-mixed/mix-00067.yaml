format: fisra-scenario/1
name: mix-00067
description: 'generated: overtaking, radar vs dark, conflict'
duration_s: 96.0
aircraft:
- id: uav1
  start:
    north_m: 285.15
    east_m: -898.83
    alt_m: 123.73
    airspeed_mps: 20.202
    heading_deg: 107.601
  target:
    north_m: -567.48
    east_m: 1788.77
    alt_m: 123.73
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: 271.69
    east_m: -2058.62
    alt_m: 107.71
    airspeed_mps: 47.053
    heading_deg: 99.235
  target:
    north_m: -270.41
    east_m: 1275.47
    alt_m: 107.71
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
