format: fisra-scenario/1
name: mix-00107
description: 'generated: overtaking, adsb vs dark, conflict'
duration_s: 93.1
aircraft:
- id: uav1
  start:
    north_m: 293.54
    east_m: 798.22
    alt_m: 145.75
    airspeed_mps: 19.388
    heading_deg: 249.809
  target:
    north_m: -369.64
    east_m: -1005.17
    alt_m: 145.75
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 326.14
    east_m: 1132.77
    alt_m: 155.72
    airspeed_mps: 29.402
    heading_deg: 254.494
  target:
    north_m: -334.63
    east_m: -1248.88
    alt_m: 155.72
  sensors:
  - radar
  avoidance: false
  adsb_out: false
