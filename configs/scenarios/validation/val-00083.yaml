format: fisra-scenario/1
name: val-00083
description: 'generated: crossing, cooperative, conflict'
duration_s: 85.7
aircraft:
- id: uav1
  start:
    north_m: -775.35
    east_m: 107.13
    alt_m: 147.24
    airspeed_mps: 20.45
    heading_deg: 352.134
  target:
    north_m: 1667.72
    east_m: -230.42
    alt_m: 147.24
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 137.42
    east_m: -749.57
    alt_m: 154.64
    airspeed_mps: 19.268
    heading_deg: 101.169
  target:
    north_m: -361.75
    east_m: 1778.54
    alt_m: 154.64
  sensors:
  - radar
  - adsb
