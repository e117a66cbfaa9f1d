format: fisra-scenario/1
name: mix-00018
description: 'generated: vertical, radar vs adsb-out, conflict'
duration_s: 98.1
aircraft:
- id: uav1
  start:
    north_m: 311.41
    east_m: -1158.65
    alt_m: 170.61
    airspeed_mps: 29.339
    heading_deg: 105.044
  target:
    north_m: -274.03
    east_m: 1019.55
    alt_m: 170.61
  sensors:
  - radar
- id: uav2
  start:
    north_m: -687.35
    east_m: 729.33
    alt_m: 280.7
    airspeed_mps: 22.651
    heading_deg: 317.387
  target:
    north_m: 1007.38
    east_m: -829.75
    alt_m: 111.02
  climb_max_mps: 1.49
  sensors:
  - radar
  - adsb
  avoidance: false
