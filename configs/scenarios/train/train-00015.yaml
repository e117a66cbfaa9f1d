format: fisra-scenario/1
name: train-00015
description: 'generated: overtaking, cooperative, conflict'
duration_s: 88.9
aircraft:
- id: uav1
  start:
    north_m: 167.97
    east_m: 785.09
    alt_m: 181.71
    airspeed_mps: 19.853
    heading_deg: 257.923
  target:
    north_m: -275.47
    east_m: -1287.52
    alt_m: 181.71
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 278.38
    east_m: 1129.53
    alt_m: 160.8
    airspeed_mps: 34.0
    heading_deg: 256.261
  target:
    north_m: -240.77
    east_m: -993.76
    alt_m: 160.8
  sensors:
  - radar
  - adsb
