format: fisra-scenario/1
name: val-00041
description: 'generated: vertical, radar vs adsb-out, conflict'
duration_s: 95.8
aircraft:
- id: uav1
  start:
    north_m: -726.34
    east_m: -518.83
    alt_m: 175.87
    airspeed_mps: 18.967
    heading_deg: 35.539
  target:
    north_m: 1197.0
    east_m: 855.03
    alt_m: 175.87
  sensors:
  - radar
- id: uav2
  start:
    north_m: -309.24
    east_m: 1143.07
    alt_m: 60.0
    airspeed_mps: 29.801
    heading_deg: 286.257
  target:
    north_m: 364.05
    east_m: -1165.81
    alt_m: 243.78
  climb_max_mps: 1.698
  sensors:
  - radar
  avoidance: false
