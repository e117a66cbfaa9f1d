format: fisra-scenario/1
name: train-00017
description: 'generated: crossing, radar-only, conflict'
duration_s: 89.2
aircraft:
- id: uav1
  start:
    north_m: -960.77
    east_m: 6.12
    alt_m: 164.34
    airspeed_mps: 24.908
    heading_deg: 359.635
  target:
    north_m: 1458.05
    east_m: -9.29
    alt_m: 164.34
  sensors:
  - radar
- id: uav2
  start:
    north_m: -149.14
    east_m: 1097.3
    alt_m: 167.21
    airspeed_mps: 29.6
    heading_deg: 280.21
  target:
    north_m: 380.78
    east_m: -1844.82
    alt_m: 167.21
  sensors:
  - radar
