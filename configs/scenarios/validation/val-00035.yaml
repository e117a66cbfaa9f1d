format: fisra-scenario/1
name: val-00035
description: 'generated: vertical, radar-only, conflict'
duration_s: 109.2
aircraft:
- id: uav1
  start:
    north_m: 410.28
    east_m: -1280.73
    alt_m: 214.61
    airspeed_mps: 25.617
    heading_deg: 107.763
  target:
    north_m: -517.02
    east_m: 1613.9
    alt_m: 214.61
  sensors:
  - radar
- id: uav2
  start:
    north_m: 1074.57
    east_m: 861.64
    alt_m: 387.65
    airspeed_mps: 27.385
    heading_deg: 220.025
  target:
    north_m: -914.88
    east_m: -809.16
    alt_m: 106.49
  climb_max_mps: 2.703
  sensors:
  - radar
