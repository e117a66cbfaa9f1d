format: fisra-scenario/1
name: mix-00103
description: 'generated: vertical, radar vs dark, conflict'
duration_s: 105.6
aircraft:
- id: uav1
  start:
    north_m: 945.36
    east_m: -473.57
    alt_m: 213.71
    airspeed_mps: 19.938
    heading_deg: 153.392
  target:
    north_m: -989.73
    east_m: 495.79
    alt_m: 213.71
  sensors:
  - radar
- id: uav2
  start:
    north_m: 1141.23
    east_m: 250.21
    alt_m: 287.36
    airspeed_mps: 19.66
    heading_deg: 194.204
  target:
    north_m: -1466.4
    east_m: -409.8
    alt_m: 156.67
  climb_max_mps: 1.426
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
