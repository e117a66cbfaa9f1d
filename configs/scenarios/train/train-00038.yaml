format: fisra-scenario/1
name: train-00038
description: 'generated: head-on, cooperative, conflict'
duration_s: 104.8
aircraft:
- id: uav1
  start:
    north_m: -922.86
    east_m: -503.61
    alt_m: 279.77
    airspeed_mps: 19.404
    heading_deg: 28.621
  target:
    north_m: 1579.29
    east_m: 861.82
    alt_m: 279.77
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1136.93
    east_m: 493.98
    alt_m: 269.6
    airspeed_mps: 24.294
    heading_deg: 206.123
  target:
    north_m: -1671.71
    east_m: -883.35
    alt_m: 269.6
  sensors:
  - radar
  - adsb
