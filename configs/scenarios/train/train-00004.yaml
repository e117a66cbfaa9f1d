format: fisra-scenario/1
name: train-00004
description: 'generated: converging, radar-only, conflict'
duration_s: 91.9
aircraft:
- id: uav1
  start:
    north_m: 519.24
    east_m: -1023.32
    alt_m: 125.31
    airspeed_mps: 27.661
    heading_deg: 115.806
  target:
    north_m: -835.88
    east_m: 1779.14
    alt_m: 125.31
  sensors:
  - radar
- id: uav2
  start:
    north_m: 579.11
    east_m: 761.97
    alt_m: 132.98
    airspeed_mps: 23.073
    heading_deg: 232.796
  target:
    north_m: -959.93
    east_m: -1265.31
    alt_m: 132.98
  sensors:
  - radar
- id: uav3
  start:
    north_m: -1145.3
    east_m: 194.93
    alt_m: 133.71
    airspeed_mps: 27.922
    heading_deg: 349.907
  target:
    north_m: 1844.8
    east_m: -337.31
    alt_m: 133.71
  sensors:
  - radar
