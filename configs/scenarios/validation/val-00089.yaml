format: fisra-scenario/1
name: val-00089
description: 'generated: crossing, cooperative, conflict'
duration_s: 103.3
aircraft:
- id: uav1
  start:
    north_m: 1056.84
    east_m: -902.71
    alt_m: 161.77
    airspeed_mps: 29.062
    heading_deg: 139.497
  target:
    north_m: -1315.21
    east_m: 1123.4
    alt_m: 161.77
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1088.33
    east_m: 485.75
    alt_m: 179.28
    airspeed_mps: 22.624
    heading_deg: 205.484
  target:
    north_m: -1569.05
    east_m: -780.87
    alt_m: 179.28
  sensors:
  - radar
  - adsb
