format: fisra-scenario/1
name: train-00025
description: 'generated: crossing, noncooperative, conflict'
duration_s: 91.5
aircraft:
- id: uav1
  start:
    north_m: -159.7
    east_m: 961.84
    alt_m: 182.62
    airspeed_mps: 23.673
    heading_deg: 279.427
  target:
    north_m: 269.11
    east_m: -1620.76
    alt_m: 182.62
  sensors:
  - radar
- id: uav2
  start:
    north_m: -1147.56
    east_m: 77.28
    alt_m: 165.52
    airspeed_mps: 27.6
    heading_deg: 358.284
  target:
    north_m: 1515.59
    east_m: -2.49
    alt_m: 165.52
  sensors:
  - radar
  avoidance: false
  adsb_out: false
