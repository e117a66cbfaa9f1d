format: fisra-scenario/1
name: val-00052
description: 'generated: crossing, radar-only, conflict'
duration_s: 89.4
aircraft:
- id: uav1
  start:
    north_m: -443.55
    east_m: -958.24
    alt_m: 232.99
    airspeed_mps: 26.859
    heading_deg: 65.161
  target:
    north_m: 732.09
    east_m: 1581.57
    alt_m: 232.99
  sensors:
  - radar
- id: uav2
  start:
    north_m: 42.66
    east_m: 1095.18
    alt_m: 212.38
    airspeed_mps: 29.958
    heading_deg: 270.992
  target:
    north_m: 84.88
    east_m: -1341.97
    alt_m: 212.38
  sensors:
  - radar
