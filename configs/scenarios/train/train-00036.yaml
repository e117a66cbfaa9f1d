format: fisra-scenario/1
name: train-00036
description: 'generated: head-on, cooperative, conflict'
duration_s: 101.2
aircraft:
- id: uav1
  start:
    north_m: 855.39
    east_m: -1013.34
    alt_m: 178.97
    airspeed_mps: 29.221
    heading_deg: 130.169
  target:
    north_m: -969.04
    east_m: 1147.98
    alt_m: 178.97
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -790.96
    east_m: 792.71
    alt_m: 199.26
    airspeed_mps: 25.078
    heading_deg: 318.383
  target:
    north_m: 824.11
    east_m: -642.07
    alt_m: 199.26
  sensors:
  - radar
  - adsb
