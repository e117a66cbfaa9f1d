format: fisra-scenario/1
name: val-00053
description: 'generated: head-on, adsb vs adsb-out, conflict'
duration_s: 92.0
aircraft:
- id: uav1
  start:
    north_m: 759.57
    east_m: 492.04
    alt_m: 218.71
    airspeed_mps: 21.002
    heading_deg: 212.935
  target:
    north_m: -1562.89
    east_m: -1012.44
    alt_m: 218.71
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -1580.81
    east_m: -1283.1
    alt_m: 223.9
    airspeed_mps: 53.693
    heading_deg: 41.366
  target:
    north_m: 798.81
    east_m: 812.32
    alt_m: 223.9
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
