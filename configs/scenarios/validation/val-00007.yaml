format: fisra-scenario/1
name: val-00007
description: 'generated: head-on, cooperative, conflict'
duration_s: 101.7
aircraft:
- id: uav1
  start:
    north_m: 1099.72
    east_m: 378.31
    alt_m: 264.53
    airspeed_mps: 25.376
    heading_deg: 198.984
  target:
    north_m: -1186.68
    east_m: -408.22
    alt_m: 264.53
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -912.74
    east_m: -373.08
    alt_m: 279.22
    airspeed_mps: 19.033
    heading_deg: 28.269
  target:
    north_m: 1385.76
    east_m: 862.92
    alt_m: 279.22
  sensors:
  - radar
  - adsb
