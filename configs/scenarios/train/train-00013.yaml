format: fisra-scenario/1
name: train-00013
description: 'generated: crossing, radar-only, conflict'
duration_s: 100.3
aircraft:
- id: uav1
  start:
    north_m: -1190.34
    east_m: -565.3
    alt_m: 125.42
    airspeed_mps: 29.424
    heading_deg: 25.403
  target:
    north_m: 1364.27
    east_m: 647.9
    alt_m: 125.42
  sensors:
  - radar
- id: uav2
  start:
    north_m: -909.55
    east_m: 281.61
    alt_m: 134.16
    airspeed_mps: 19.852
    heading_deg: 343.206
  target:
    north_m: 1117.62
    east_m: -330.21
    alt_m: 134.16
  sensors:
  - radar
