format: fisra-scenario/1
name: train-00029
description: 'generated: vertical, noncooperative, symmetric conflict'
duration_s: 89.2
aircraft:
- id: uav1
  start:
    north_m: -33.27
    east_m: 1015.62
    alt_m: 239.91
    airspeed_mps: 26.953
    heading_deg: 271.876
  target:
    north_m: 44.5
    east_m: -1358.33
    alt_m: 239.91
  sensors:
  - radar
- id: uav2
  start:
    north_m: 557.37
    east_m: -849.67
    alt_m: 325.56
    airspeed_mps: 26.953
    heading_deg: 123.264
  target:
    north_m: -745.45
    east_m: 1136.38
    alt_m: 170.28
  climb_max_mps: 1.741
  sensors:
  - radar
  avoidance: false
  adsb_out: false
