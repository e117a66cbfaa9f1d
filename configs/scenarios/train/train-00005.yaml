format: fisra-scenario/1
name: train-00005
description: 'generated: head-on, cooperative, conflict'
duration_s: 87.6
aircraft:
- id: uav1
  start:
    north_m: -613.9
    east_m: -889.63
    alt_m: 221.31
    airspeed_mps: 28.408
    heading_deg: 55.392
  target:
    north_m: 1028.17
    east_m: 1489.95
    alt_m: 221.31
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 592.02
    east_m: 738.65
    alt_m: 232.57
    airspeed_mps: 25.586
    heading_deg: 234.052
  target:
    north_m: -750.41
    east_m: -1112.58
    alt_m: 232.57
  sensors:
  - radar
  - adsb
