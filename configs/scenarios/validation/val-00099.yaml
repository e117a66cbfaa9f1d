format: fisra-scenario/1
name: val-00099
description: 'generated: vertical, radar-only, conflict'
duration_s: 85.2
aircraft:
- id: uav1
  start:
    north_m: -896.11
    east_m: 350.64
    alt_m: 120.72
    airspeed_mps: 26.389
    heading_deg: 338.63
  target:
    north_m: 1593.63
    east_m: -623.58
    alt_m: 120.72
  sensors:
  - radar
- id: uav2
  start:
    north_m: -782.44
    east_m: 301.22
    alt_m: 205.39
    airspeed_mps: 23.901
    heading_deg: 338.013
  target:
    north_m: 1089.84
    east_m: -454.74
    alt_m: 67.75
  climb_max_mps: 1.324
  sensors:
  - radar
