format: fisra-scenario/1
name: val-00033
description: 'generated: crossing, radar+adsb vs adsb-out, conflict'
duration_s: 96.4
aircraft:
- id: uav1
  start:
    north_m: 1146.54
    east_m: -417.64
    alt_m: 153.12
    airspeed_mps: 29.331
    heading_deg: 159.985
  target:
    north_m: -1269.97
    east_m: 462.6
    alt_m: 153.12
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 218.8
    east_m: 1101.98
    alt_m: 131.99
    airspeed_mps: 24.591
    heading_deg: 262.493
  target:
    north_m: -98.8
    east_m: -1308.29
    alt_m: 131.99
  sensors:
  - radar
  avoidance: false
