format: fisra-scenario/1
name: val-00058
description: 'generated: overtaking, radar-only, conflict'
duration_s: 108.5
aircraft:
- id: uav1
  start:
    north_m: 718.55
    east_m: 863.26
    alt_m: 170.82
    airspeed_mps: 20.422
    heading_deg: 230.227
  target:
    north_m: -863.14
    east_m: -1036.98
    alt_m: 170.82
  sensors:
  - radar
- id: uav2
  start:
    north_m: 962.75
    east_m: 1201.22
    alt_m: 174.34
    airspeed_mps: 30.957
    heading_deg: 231.312
  target:
    north_m: -730.36
    east_m: -913.06
    alt_m: 174.34
  sensors:
  - radar
