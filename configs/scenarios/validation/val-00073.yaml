format: fisra-scenario/1
name: val-00073
description: 'generated: vertical, adsb-only, conflict'
duration_s: 91.1
aircraft:
- id: uav1
  start:
    north_m: -718.48
    east_m: 653.44
    alt_m: 264.08
    airspeed_mps: 23.432
    heading_deg: 317.714
  target:
    north_m: 1317.56
    east_m: -1198.29
    alt_m: 264.08
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -519.28
    east_m: 966.76
    alt_m: 328.54
    airspeed_mps: 29.414
    heading_deg: 300.084
  target:
    north_m: 863.31
    east_m: -1419.86
    alt_m: 211.21
  climb_max_mps: 1.322
  sensors:
  - adsb
