format: fisra-scenario/1
name: val-00002
description: 'generated: vertical, cooperative, conflict'
duration_s: 90.0
aircraft:
- id: uav1
  start:
    north_m: -608.78
    east_m: -779.12
    alt_m: 261.51
    airspeed_mps: 24.199
    heading_deg: 51.997
  target:
    north_m: 1165.06
    east_m: 1491.05
    alt_m: 261.51
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -878.65
    east_m: -269.83
    alt_m: 372.88
    airspeed_mps: 25.121
    heading_deg: 18.352
  target:
    north_m: 1600.11
    east_m: 552.45
    alt_m: 186.46
  climb_max_mps: 1.876
  sensors:
  - radar
  - adsb
