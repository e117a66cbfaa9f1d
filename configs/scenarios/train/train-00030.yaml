format: fisra-scenario/1
name: train-00030
description: 'generated: head-on, radar vs adsb-out, conflict'
duration_s: 94.1
aircraft:
- id: uav1
  start:
    north_m: -1040.56
    east_m: 110.45
    alt_m: 166.24
    airspeed_mps: 24.528
    heading_deg: 353.941
  target:
    north_m: 1630.95
    east_m: -173.12
    alt_m: 166.24
  sensors:
  - radar
- id: uav2
  start:
    north_m: 1026.54
    east_m: -246.74
    alt_m: 147.88
    airspeed_mps: 25.239
    heading_deg: 171.177
  target:
    north_m: -1426.64
    east_m: 134.02
    alt_m: 147.88
  sensors:
  - radar
  - adsb
  avoidance: false
