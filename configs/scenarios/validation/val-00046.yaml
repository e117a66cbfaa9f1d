format: fisra-scenario/1
name: val-00046
description: 'generated: converging, radar vs adsb-out, conflict'
duration_s: 108.1
aircraft:
- id: uav1
  start:
    north_m: 1013.63
    east_m: -575.19
    alt_m: 204.47
    airspeed_mps: 21.572
    heading_deg: 150.767
  target:
    north_m: -1384.43
    east_m: 766.83
    alt_m: 204.47
  sensors:
  - radar
- id: uav2
  start:
    north_m: -372.9
    east_m: 2508.66
    alt_m: 183.37
    airspeed_mps: 47.504
    heading_deg: 278.344
  target:
    north_m: 238.04
    east_m: -1656.64
    alt_m: 183.37
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: -2307.92
    east_m: -1311.89
    alt_m: 200.85
    airspeed_mps: 52.906
    heading_deg: 29.686
  target:
    north_m: 1361.18
    east_m: 779.76
    alt_m: 200.85
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
