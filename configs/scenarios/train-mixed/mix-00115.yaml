format: fisra-scenario/1
name: mix-00115
description: 'generated: head-on, radar vs dark, conflict'
duration_s: 103.1
aircraft:
- id: uav1
  start:
    north_m: 1025.26
    east_m: -185.56
    alt_m: 134.06
    airspeed_mps: 20.36
    heading_deg: 169.741
  target:
    north_m: -1434.0
    east_m: 259.53
    alt_m: 134.06
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: -988.32
    east_m: 296.85
    alt_m: 118.29
    airspeed_mps: 20.619
    heading_deg: 344.186
  target:
    north_m: 991.74
    east_m: -263.98
    alt_m: 118.29
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
