format: fisra-scenario/1
name: train-00037
description: 'generated: crossing, cooperative, conflict'
duration_s: 89.0
aircraft:
- id: uav1
  start:
    north_m: 491.35
    east_m: -814.33
    alt_m: 151.93
    airspeed_mps: 24.359
    heading_deg: 121.106
  target:
    north_m: -816.48
    east_m: 1353.18
    alt_m: 151.93
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -881.17
    east_m: -244.08
    alt_m: 157.4
    airspeed_mps: 23.338
    heading_deg: 17.18
  target:
    north_m: 1745.21
    east_m: 567.94
    alt_m: 157.4
  sensors:
  - radar
  - adsb
