format: fisra-scenario/1
name: val-00067
description: 'generated: vertical, cooperative, conflict'
duration_s: 95.3
aircraft:
- id: uav1
  start:
    north_m: 1064.0
    east_m: 79.91
    alt_m: 240.87
    airspeed_mps: 25.041
    heading_deg: 184.295
  target:
    north_m: -1448.81
    east_m: -108.81
    alt_m: 240.87
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -806.11
    east_m: 477.33
    alt_m: 377.76
    airspeed_mps: 20.164
    heading_deg: 335.657
  target:
    north_m: 1088.62
    east_m: -379.89
    alt_m: 142.26
  climb_max_mps: 2.465
  sensors:
  - radar
  - adsb
