format: fisra-scenario/1
name: val-00031
description: 'generated: crossing, cooperative, conflict'
duration_s: 107.1
aircraft:
- id: uav1
  start:
    north_m: 1047.18
    east_m: -534.74
    alt_m: 217.69
    airspeed_mps: 23.699
    heading_deg: 152.949
  target:
    north_m: -895.87
    east_m: 457.48
    alt_m: 217.69
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 647.99
    east_m: 1203.44
    alt_m: 223.8
    airspeed_mps: 24.856
    heading_deg: 245.08
  target:
    north_m: -639.02
    east_m: -1566.61
    alt_m: 223.8
  sensors:
  - radar
  - adsb
