format: fisra-scenario/1
name: mix-00030
description: 'generated: head-on, radar vs adsb-out, conflict'
duration_s: 91.8
aircraft:
- id: uav1
  start:
    north_m: -547.03
    east_m: -792.67
    alt_m: 168.91
    airspeed_mps: 23.649
    heading_deg: 55.39
  target:
    north_m: 824.39
    east_m: 1194.58
    alt_m: 168.91
  sensors:
  - radar
- id: uav2
  start:
    north_m: 601.64
    east_m: 779.85
    alt_m: 168.69
    airspeed_mps: 25.579
    heading_deg: 236.882
  target:
    north_m: -515.05
    east_m: -931.97
    alt_m: 168.69
  sensors:
  - radar
  avoidance: false
