format: fisra-scenario/1
name: val-00036
description: 'generated: overtaking, noncooperative, conflict'
duration_s: 108.4
aircraft:
- id: uav1
  start:
    north_m: 1080.22
    east_m: 14.44
    alt_m: 248.89
    airspeed_mps: 18.697
    heading_deg: 180.766
  target:
    north_m: -1511.47
    east_m: -20.2
    alt_m: 248.89
  sensors:
  - radar
- id: uav2
  start:
    north_m: 1472.44
    east_m: 240.48
    alt_m: 234.88
    airspeed_mps: 32.102
    heading_deg: 189.326
  target:
    north_m: -1025.78
    east_m: -169.77
    alt_m: 234.88
  sensors:
  - radar
  avoidance: false
  adsb_out: false
