format: fisra-scenario/1
name: mix-00031
description: 'generated: crossing, radar vs dark, conflict'
duration_s: 99.7
aircraft:
- id: uav1
  start:
    north_m: 980.82
    east_m: 26.97
    alt_m: 275.53
    airspeed_mps: 20.267
    heading_deg: 181.575
  target:
    north_m: -1341.07
    east_m: -36.87
    alt_m: 275.53
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: -452.77
    east_m: 2278.42
    alt_m: 290.55
    airspeed_mps: 50.95
    heading_deg: 282.921
  target:
    north_m: 388.93
    east_m: -1390.52
    alt_m: 290.55
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
  adsb_out: false
