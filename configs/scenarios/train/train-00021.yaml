format: fisra-scenario/1
name: train-00021
description: 'generated: head-on, radar-only, conflict'
duration_s: 105.7
aircraft:
- id: uav1
  start:
    north_m: 623.04
    east_m: 990.3
    alt_m: 250.04
    airspeed_mps: 23.273
    heading_deg: 237.825
  target:
    north_m: -735.48
    east_m: -1169.02
    alt_m: 250.04
  sensors:
  - radar
- id: uav2
  start:
    north_m: -797.97
    east_m: -1012.58
    alt_m: 258.26
    airspeed_mps: 25.588
    heading_deg: 56.693
  target:
    north_m: 826.89
    east_m: 1460.4
    alt_m: 258.26
  sensors:
  - radar
