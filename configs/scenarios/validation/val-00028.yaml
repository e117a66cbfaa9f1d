format: fisra-scenario/1
name: val-00028
description: 'generated: vertical, radar-only, conflict'
duration_s: 103.7
aircraft:
- id: uav1
  start:
    north_m: 1144.41
    east_m: 186.36
    alt_m: 190.78
    airspeed_mps: 22.909
    heading_deg: 189.249
  target:
    north_m: -1826.98
    east_m: -297.5
    alt_m: 190.78
  sensors:
  - radar
- id: uav2
  start:
    north_m: -779.84
    east_m: -650.73
    alt_m: 319.2
    airspeed_mps: 19.449
    heading_deg: 40.152
  target:
    north_m: 895.07
    east_m: 762.29
    alt_m: 114.62
  climb_max_mps: 1.904
  sensors:
  - radar
