format: fisra-scenario/1
name: train-00042
description: 'generated: overtaking, radar vs adsb-out, conflict'
duration_s: 96.1
aircraft:
- id: uav1
  start:
    north_m: -305.02
    east_m: 887.69
    alt_m: 130.03
    airspeed_mps: 20.427
    heading_deg: 288.963
  target:
    north_m: 505.95
    east_m: -1472.43
    alt_m: 130.03
  sensors:
  - radar
- id: uav2
  start:
    north_m: -293.76
    east_m: 1210.69
    alt_m: 148.22
    airspeed_mps: 29.131
    heading_deg: 285.511
  target:
    north_m: 517.09
    east_m: -1710.91
    alt_m: 148.22
  sensors:
  - adsb
  avoidance: false
