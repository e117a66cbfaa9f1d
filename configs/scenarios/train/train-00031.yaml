format: fisra-scenario/1
name: train-00031
description: 'generated: overtaking, cooperative, conflict'
duration_s: 93.2
aircraft:
- id: uav1
  start:
    north_m: -418.92
    east_m: 803.96
    alt_m: 217.1
    airspeed_mps: 21.864
    heading_deg: 297.523
  target:
    north_m: 481.75
    east_m: -924.54
    alt_m: 217.1
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -776.77
    east_m: 1194.31
    alt_m: 198.64
    airspeed_mps: 34.0
    heading_deg: 306.186
  target:
    north_m: 1118.4
    east_m: -1396.46
    alt_m: 198.64
  sensors:
  - radar
  - adsb
