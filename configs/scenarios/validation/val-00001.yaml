format: fisra-scenario/1
name: val-00001
description: 'generated: head-on, adsb vs adsb-out, conflict'
duration_s: 102.3
aircraft:
- id: uav1
  start:
    north_m: 966.09
    east_m: -857.68
    alt_m: 137.15
    airspeed_mps: 28.191
    heading_deg: 138.402
  target:
    north_m: -1051.84
    east_m: 933.81
    alt_m: 137.15
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -948.24
    east_m: 759.32
    alt_m: 122.25
    airspeed_mps: 25.733
    heading_deg: 321.905
  target:
    north_m: 1201.56
    east_m: -926.05
    alt_m: 122.25
  sensors:
  - adsb
  avoidance: false
