format: fisra-scenario/1
name: val-00054
description: 'generated: overtaking, cooperative, conflict'
duration_s: 96.7
aircraft:
- id: uav1
  start:
    north_m: -981.59
    east_m: -201.83
    alt_m: 197.95
    airspeed_mps: 21.814
    heading_deg: 11.619
  target:
    north_m: 1733.55
    east_m: 356.45
    alt_m: 197.95
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1291.09
    east_m: -431.28
    alt_m: 213.64
    airspeed_mps: 34.0
    heading_deg: 18.599
  target:
    north_m: 920.1
    east_m: 312.83
    alt_m: 213.64
  sensors:
  - radar
  - adsb
