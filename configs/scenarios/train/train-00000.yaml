format: fisra-scenario/1
name: train-00000
description: 'generated: crossing, adsb-only, conflict'
duration_s: 92.8
aircraft:
- id: uav1
  start:
    north_m: -986.49
    east_m: -317.75
    alt_m: 187.73
    airspeed_mps: 24.458
    heading_deg: 17.854
  target:
    north_m: 1702.3
    east_m: 548.31
    alt_m: 187.73
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 347.79
    east_m: 803.68
    alt_m: 183.19
    airspeed_mps: 21.957
    heading_deg: 252.362
  target:
    north_m: -325.08
    east_m: -1312.61
    alt_m: 183.19
  sensors:
  - adsb
