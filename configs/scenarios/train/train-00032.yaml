format: fisra-scenario/1
name: train-00032
description: 'generated: head-on, cooperative, conflict'
duration_s: 95.9
aircraft:
- id: uav1
  start:
    north_m: -406.02
    east_m: -968.37
    alt_m: 215.68
    airspeed_mps: 25.283
    heading_deg: 67.253
  target:
    north_m: 437.18
    east_m: 1042.7
    alt_m: 215.68
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 546.45
    east_m: 980.67
    alt_m: 211.37
    airspeed_mps: 26.743
    heading_deg: 243.928
  target:
    north_m: -528.47
    east_m: -1216.21
    alt_m: 211.37
  sensors:
  - radar
  - adsb
