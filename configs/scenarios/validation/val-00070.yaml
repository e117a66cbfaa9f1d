format: fisra-scenario/1
name: val-00070
description: 'generated: overtaking, noncooperative, conflict'
duration_s: 89.2
aircraft:
- id: uav1
  start:
    north_m: -791.98
    east_m: -12.98
    alt_m: 194.7
    airspeed_mps: 18.733
    heading_deg: 0.939
  target:
    north_m: 1727.8
    east_m: 28.31
    alt_m: 194.7
  sensors:
  - radar
- id: uav2
  start:
    north_m: -1191.2
    east_m: -107.88
    alt_m: 184.67
    airspeed_mps: 31.955
    heading_deg: 5.989
  target:
    north_m: 1457.57
    east_m: 170.0
    alt_m: 184.67
  sensors:
  - radar
  avoidance: false
  adsb_out: false
