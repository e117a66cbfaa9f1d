format: fisra-scenario/1
name: val-00010
description: 'generated: head-on, noncooperative, conflict'
duration_s: 102.4
aircraft:
- id: uav1
  start:
    north_m: -890.77
    east_m: -907.44
    alt_m: 133.91
    airspeed_mps: 28.697
    heading_deg: 45.531
  target:
    north_m: 807.84
    east_m: 822.96
    alt_m: 133.91
  sensors:
  - radar
- id: uav2
  start:
    north_m: 722.53
    east_m: 753.21
    alt_m: 138.33
    airspeed_mps: 20.895
    heading_deg: 229.287
  target:
    north_m: -865.53
    east_m: -1092.23
    alt_m: 138.33
  sensors:
  - radar
  avoidance: false
  adsb_out: false
