format: fisra-scenario/1
name: train-00012
description: 'generated: head-on, adsb-only, conflict'
duration_s: 98.2
aircraft:
- id: uav1
  start:
    north_m: -429.79
    east_m: -839.45
    alt_m: 217.85
    airspeed_mps: 19.903
    heading_deg: 62.888
  target:
    north_m: 526.07
    east_m: 1027.51
    alt_m: 217.85
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 559.64
    east_m: 1151.54
    alt_m: 202.19
    airspeed_mps: 29.424
    heading_deg: 244.263
  target:
    north_m: -652.2
    east_m: -1362.28
    alt_m: 202.19
  sensors:
  - adsb
