format: fisra-scenario/1
name: val-00069
description: 'generated: crossing, radar-only, conflict'
duration_s: 85.3
aircraft:
- id: uav1
  start:
    north_m: 648.36
    east_m: 308.07
    alt_m: 195.11
    airspeed_mps: 18.782
    heading_deg: 205.415
  target:
    north_m: -948.67
    east_m: -450.77
    alt_m: 195.11
  sensors:
  - radar
- id: uav2
  start:
    north_m: 236.39
    east_m: -660.84
    alt_m: 181.66
    airspeed_mps: 19.894
    heading_deg: 114.866
  target:
    north_m: -811.82
    east_m: 1600.8
    alt_m: 181.66
  sensors:
  - radar
