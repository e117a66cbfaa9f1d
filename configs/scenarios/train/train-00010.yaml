format: fisra-scenario/1
name: train-00010
description: 'generated: crossing, radar-only, conflict'
duration_s: 105.2
aircraft:
- id: uav1
  start:
    north_m: 1146.99
    east_m: 192.65
    alt_m: 220.85
    airspeed_mps: 23.725
    heading_deg: 189.534
  target:
    north_m: -1205.62
    east_m: -202.5
    alt_m: 220.85
  sensors:
  - radar
- id: uav2
  start:
    north_m: 447.25
    east_m: -915.57
    alt_m: 233.89
    airspeed_mps: 19.531
    heading_deg: 117.475
  target:
    north_m: -759.62
    east_m: 1405.29
    alt_m: 233.89
  sensors:
  - radar
