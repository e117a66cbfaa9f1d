format: fisra-scenario/1
name: train-00013
description: 'generated: head-on, noncooperative, symmetric conflict'
duration_s: 86.1
aircraft:
- id: uav1
  start:
    north_m: -1046.4
    east_m: 332.46
    alt_m: 147.97
    airspeed_mps: 29.488
    heading_deg: 342.374
  target:
    north_m: 1862.41
    east_m: -591.72
    alt_m: 147.97
  sensors:
  - radar
- id: uav2
  start:
    north_m: 1046.4
    east_m: -332.46
    alt_m: 147.97
    airspeed_mps: 29.488
    heading_deg: 162.374
  target:
    north_m: -1862.41
    east_m: 591.72
    alt_m: 147.97
  sensors:
  - radar
  avoidance: false
  adsb_out: false
