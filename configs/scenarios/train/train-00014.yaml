format: fisra-scenario/1
name: train-00014
description: 'generated: vertical, radar-only, symmetric conflict'
duration_s: 88.0
aircraft:
- id: uav1
  start:
    north_m: -53.3
    east_m: 817.35
    alt_m: 177.64
    airspeed_mps: 21.172
    heading_deg: 273.731
  target:
    north_m: 83.84
    east_m: -1285.6
    alt_m: 177.64
  sensors:
  - radar
- id: uav2
  start:
    north_m: 514.45
    east_m: -637.37
    alt_m: 67.29
    airspeed_mps: 21.172
    heading_deg: 128.909
  target:
    north_m: -809.18
    east_m: 1002.51
    alt_m: 269.7
  climb_max_mps: 2.301
  sensors:
  - radar
