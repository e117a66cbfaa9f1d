format: fisra-scenario/1
name: val-00089
description: 'generated: crossing, radar-only, conflict'
duration_s: 99.9
aircraft:
- id: uav1
  start:
    north_m: 90.61
    east_m: 931.48
    alt_m: 266.13
    airspeed_mps: 18.37
    heading_deg: 264.444
  target:
    north_m: -111.46
    east_m: -1145.77
    alt_m: 266.13
  sensors:
  - radar
- id: uav2
  start:
    north_m: 1125.11
    east_m: 525.82
    alt_m: 279.26
    airspeed_mps: 29.256
    heading_deg: 205.479
  target:
    north_m: -1119.59
    east_m: -543.86
    alt_m: 279.26
  sensors:
  - radar
