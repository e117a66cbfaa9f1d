format: fisra-scenario/1
name: train-00007
description: 'generated: overtaking, radar vs dark, conflict'
duration_s: 109.4
aircraft:
- id: uav1
  start:
    north_m: -439.67
    east_m: 1131.87
    alt_m: 220.04
    airspeed_mps: 21.764
    heading_deg: 291.229
  target:
    north_m: 719.91
    east_m: -1853.31
    alt_m: 220.04
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: -431.48
    east_m: 1468.87
    alt_m: 221.12
    airspeed_mps: 30.482
    heading_deg: 289.194
  target:
    north_m: 660.88
    east_m: -1669.02
    alt_m: 221.12
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
