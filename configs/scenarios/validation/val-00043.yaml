format: fisra-scenario/1
name: val-00043
description: 'generated: crossing, noncooperative, conflict'
duration_s: 89.0
aircraft:
- id: uav1
  start:
    north_m: -810.82
    east_m: -378.83
    alt_m: 269.14
    airspeed_mps: 22.503
    heading_deg: 25.043
  target:
    north_m: 1477.99
    east_m: 690.54
    alt_m: 269.14
  sensors:
  - radar
- id: uav2
  start:
    north_m: -559.61
    east_m: 509.85
    alt_m: 251.44
    airspeed_mps: 21.11
    heading_deg: 321.701
  target:
    north_m: 1221.97
    east_m: -897.14
    alt_m: 251.44
  sensors:
  - radar
  avoidance: false
  adsb_out: false
