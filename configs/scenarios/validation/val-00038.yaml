format: fisra-scenario/1
name: val-00038
description: 'generated: crossing, radar+adsb vs dark, conflict'
duration_s: 102.1
aircraft:
- id: uav1
  start:
    north_m: -1021.59
    east_m: -548.42
    alt_m: 177.58
    airspeed_mps: 24.605
    heading_deg: 28.228
  target:
    north_m: 1244.31
    east_m: 667.98
    alt_m: 177.58
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -796.42
    east_m: 2355.78
    alt_m: 198.86
    airspeed_mps: 55.985
    heading_deg: 289.361
  target:
    north_m: 530.48
    east_m: -1420.38
    alt_m: 198.86
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
