format: fisra-scenario/1
name: val-00036
description: 'generated: vertical, cooperative, conflict'
duration_s: 103.8
aircraft:
- id: uav1
  start:
    north_m: -995.21
    east_m: 196.8
    alt_m: 234.1
    airspeed_mps: 19.322
    heading_deg: 348.814
  target:
    north_m: 1090.23
    east_m: -215.59
    alt_m: 234.1
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 183.05
    east_m: -1352.72
    alt_m: 161.54
    airspeed_mps: 26.404
    heading_deg: 100.959
  target:
    north_m: -430.84
    east_m: 1817.6
    alt_m: 291.01
  climb_max_mps: 1.423
  sensors:
  - radar
  - adsb
