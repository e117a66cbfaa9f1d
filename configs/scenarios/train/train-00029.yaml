format: fisra-scenario/1
name: train-00029
description: 'generated: vertical, adsb-only, conflict'
duration_s: 102.7
aircraft:
- id: uav1
  start:
    north_m: -917.31
    east_m: -936.96
    alt_m: 235.71
    airspeed_mps: 28.659
    heading_deg: 45.607
  target:
    north_m: 962.9
    east_m: 983.53
    alt_m: 235.71
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 1220.57
    east_m: -665.55
    alt_m: 299.26
    airspeed_mps: 28.87
    heading_deg: 154.646
  target:
    north_m: -1299.3
    east_m: 528.48
    alt_m: 187.9
  climb_max_mps: 1.195
  sensors:
  - adsb
