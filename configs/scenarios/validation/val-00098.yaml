format: fisra-scenario/1
name: val-00098
description: 'generated: overtaking, cooperative, conflict'
duration_s: 108.2
aircraft:
- id: uav1
  start:
    north_m: -397.22
    east_m: 1070.25
    alt_m: 198.04
    airspeed_mps: 21.283
    heading_deg: 290.362
  target:
    north_m: 450.33
    east_m: -1213.33
    alt_m: 198.04
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -395.06
    east_m: 1403.82
    alt_m: 207.49
    airspeed_mps: 30.146
    heading_deg: 285.743
  target:
    north_m: 394.71
    east_m: -1397.74
    alt_m: 207.49
  sensors:
  - radar
  - adsb
