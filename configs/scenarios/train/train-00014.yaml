format: fisra-scenario/1
name: train-00014
description: 'generated: vertical, cooperative, conflict'
duration_s: 86.1
aircraft:
- id: uav1
  start:
    north_m: -1044.07
    east_m: 331.72
    alt_m: 147.97
    airspeed_mps: 29.45
    heading_deg: 342.374
  target:
    north_m: 1847.73
    east_m: -587.06
    alt_m: 147.97
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 775.81
    east_m: -530.95
    alt_m: 273.97
    airspeed_mps: 27.559
    heading_deg: 147.0
  target:
    north_m: -867.16
    east_m: 536.0
    alt_m: 40.37
  climb_max_mps: 2.69
  sensors:
  - radar
  - adsb
