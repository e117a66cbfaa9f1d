format: fisra-scenario/1
name: val-00092
description: 'generated: overtaking, radar-only, conflict'
duration_s: 92.6
aircraft:
- id: uav1
  start:
    north_m: -804.01
    east_m: -192.06
    alt_m: 207.79
    airspeed_mps: 18.315
    heading_deg: 13.435
  target:
    north_m: 1250.57
    east_m: 298.73
    alt_m: 207.79
  sensors:
  - radar
- id: uav2
  start:
    north_m: -1102.38
    east_m: -107.5
    alt_m: 216.72
    airspeed_mps: 30.927
    heading_deg: 6.343
  target:
    north_m: 1203.13
    east_m: 148.79
    alt_m: 216.72
  sensors:
  - radar
