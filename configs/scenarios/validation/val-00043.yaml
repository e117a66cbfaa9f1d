format: fisra-scenario/1
name: val-00043
description: 'generated: head-on, noncooperative, conflict'
duration_s: 92.3
aircraft:
- id: uav1
  start:
    north_m: 1153.18
    east_m: 98.74
    alt_m: 151.75
    airspeed_mps: 28.533
    heading_deg: 184.894
  target:
    north_m: -1635.43
    east_m: -140.03
    alt_m: 151.75
  sensors:
  - radar
- id: uav2
  start:
    north_m: -846.52
    east_m: 118.56
    alt_m: 141.63
    airspeed_mps: 19.305
    heading_deg: 356.979
  target:
    north_m: 1415.26
    east_m: -0.8
    alt_m: 141.63
  sensors:
  - radar
  avoidance: false
  adsb_out: false
