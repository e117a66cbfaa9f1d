format: fisra-scenario/1
name: mix-00019
description: 'generated: converging, radar vs adsb-out/dark, conflict'
duration_s: 88.5
aircraft:
- id: uav1
  start:
    north_m: 653.29
    east_m: 651.79
    alt_m: 206.42
    airspeed_mps: 23.035
    heading_deg: 224.835
  target:
    north_m: -1353.36
    east_m: -1343.31
    alt_m: 206.42
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: -983.04
    east_m: 322.35
    alt_m: 205.83
    airspeed_mps: 26.168
    heading_deg: 343.222
  target:
    north_m: 1490.48
    east_m: -423.43
    alt_m: 205.83
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: -203.19
    east_m: -1993.25
    alt_m: 198.49
    airspeed_mps: 57.306
    heading_deg: 83.961
  target:
    north_m: 153.22
    east_m: 1375.81
    alt_m: 198.49
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
