format: fisra-scenario/1
name: val-00066
description: 'generated: crossing, radar-only, conflict'
duration_s: 99.2
aircraft:
- id: uav1
  start:
    north_m: 388.36
    east_m: -996.99
    alt_m: 238.08
    airspeed_mps: 23.835
    heading_deg: 111.282
  target:
    north_m: -442.28
    east_m: 1135.41
    alt_m: 238.08
  sensors:
  - radar
- id: uav2
  start:
    north_m: 1185.37
    east_m: 528.08
    alt_m: 215.41
    airspeed_mps: 27.141
    heading_deg: 206.954
  target:
    north_m: -1431.73
    east_m: -802.76
    alt_m: 215.41
  sensors:
  - radar
