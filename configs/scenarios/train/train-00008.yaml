format: fisra-scenario/1
name: train-00008
description: 'generated: vertical, radar-only, conflict'
duration_s: 104.2
aircraft:
- id: uav1
  start:
    north_m: -1076.76
    east_m: 765.52
    alt_m: 204.1
    airspeed_mps: 28.164
    heading_deg: 324.589
  target:
    north_m: 1134.9
    east_m: -806.86
    alt_m: 204.1
  sensors:
  - radar
- id: uav2
  start:
    north_m: 342.47
    east_m: 954.76
    alt_m: 139.01
    airspeed_mps: 19.494
    heading_deg: 250.873
  target:
    north_m: -398.19
    east_m: -1180.93
    alt_m: 259.13
  climb_max_mps: 1.376
  sensors:
  - radar
