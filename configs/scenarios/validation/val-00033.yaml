format: fisra-scenario/1
name: val-00033
description: 'generated: crossing, noncooperative, conflict'
duration_s: 108.1
aircraft:
- id: uav1
  start:
    north_m: 674.21
    east_m: 849.78
    alt_m: 216.45
    airspeed_mps: 19.347
    heading_deg: 231.572
  target:
    north_m: -753.13
    east_m: -949.25
    alt_m: 216.45
  sensors:
  - radar
- id: uav2
  start:
    north_m: -121.65
    east_m: -1099.16
    alt_m: 199.19
    airspeed_mps: 19.816
    heading_deg: 84.136
  target:
    north_m: 152.33
    east_m: 1568.28
    alt_m: 199.19
  sensors:
  - radar
  avoidance: false
  adsb_out: false
