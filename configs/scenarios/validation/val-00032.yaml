format: fisra-scenario/1
name: val-00032
description: 'generated: vertical, adsb-only, conflict'
duration_s: 95.9
aircraft:
- id: uav1
  start:
    north_m: -743.89
    east_m: -560.72
    alt_m: 227.74
    airspeed_mps: 19.857
    heading_deg: 37.007
  target:
    north_m: 1525.45
    east_m: 1149.82
    alt_m: 227.74
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 417.67
    east_m: 790.75
    alt_m: 142.09
    airspeed_mps: 19.719
    heading_deg: 244.227
  target:
    north_m: -457.94
    east_m: -1022.72
    alt_m: 304.22
  climb_max_mps: 1.912
  sensors:
  - adsb
