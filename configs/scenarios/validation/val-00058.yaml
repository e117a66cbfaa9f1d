format: fisra-scenario/1
name: val-00058
description: 'generated: overtaking, radar vs adsb-out, conflict'
duration_s: 107.6
aircraft:
- id: uav1
  start:
    north_m: -850.22
    east_m: -668.32
    alt_m: 138.23
    airspeed_mps: 19.4
    heading_deg: 38.169
  target:
    north_m: 1052.28
    east_m: 827.16
    alt_m: 138.23
  sensors:
  - radar
- id: uav2
  start:
    north_m: -1240.38
    east_m: -650.64
    alt_m: 156.87
    airspeed_mps: 27.948
    heading_deg: 28.828
  target:
    north_m: 1764.38
    east_m: 1003.16
    alt_m: 156.87
  sensors:
  - radar
  avoidance: false
