format: fisra-scenario/1
name: val-00089
description: 'generated: crossing, radar+adsb vs dark, conflict'
duration_s: 103.4
aircraft:
- id: uav1
  start:
    north_m: -882.31
    east_m: 777.35
    alt_m: 241.09
    airspeed_mps: 23.624
    heading_deg: 318.619
  target:
    north_m: 1323.04
    east_m: -1165.65
    alt_m: 241.09
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1594.03
    east_m: 1872.71
    alt_m: 263.48
    airspeed_mps: 53.335
    heading_deg: 230.16
  target:
    north_m: -799.26
    east_m: -995.71
    alt_m: 263.48
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
