format: fisra-scenario/1
name: train-00008
description: 'generated: vertical, radar-only, conflict'
duration_s: 99.9
aircraft:
- id: uav1
  start:
    north_m: 895.3
    east_m: 471.05
    alt_m: 266.83
    airspeed_mps: 20.554
    heading_deg: 207.75
  target:
    north_m: -1579.78
    east_m: -831.17
    alt_m: 266.83
  sensors:
  - radar
- id: uav2
  start:
    north_m: 811.14
    east_m: 350.97
    alt_m: 387.42
    airspeed_mps: 19.592
    heading_deg: 203.592
  target:
    north_m: -1261.36
    east_m: -554.14
    alt_m: 186.35
  climb_max_mps: 2.012
  sensors:
  - radar
