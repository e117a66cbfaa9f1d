format: fisra-scenario/1
name: val-00064
description: 'generated: overtaking, cooperative, conflict'
duration_s: 90.9
aircraft:
- id: uav1
  start:
    north_m: 774.75
    east_m: 429.58
    alt_m: 132.32
    airspeed_mps: 21.561
    heading_deg: 209.007
  target:
    north_m: -1286.49
    east_m: -713.32
    alt_m: 132.32
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 993.72
    east_m: 744.32
    alt_m: 117.14
    airspeed_mps: 31.922
    heading_deg: 218.425
  target:
    north_m: -872.98
    east_m: -736.53
    alt_m: 117.14
  sensors:
  - radar
  - adsb
