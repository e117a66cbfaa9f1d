format: fisra-scenario/1
name: train-00046
description: 'generated: crossing, adsb vs adsb-out, conflict'
duration_s: 90.8
aircraft:
- id: uav1
  start:
    north_m: -331.33
    east_m: 964.05
    alt_m: 209.23
    airspeed_mps: 27.587
    heading_deg: 288.967
  target:
    north_m: 338.33
    east_m: -984.39
    alt_m: 209.23
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -1038.32
    east_m: -214.48
    alt_m: 194.43
    airspeed_mps: 25.871
    heading_deg: 13.543
  target:
    north_m: 1396.03
    east_m: 371.87
    alt_m: 194.43
  sensors:
  - radar
  - adsb
  avoidance: false
