format: fisra-scenario/1
name: train-00028
description: 'generated: head-on, radar-only, conflict'
duration_s: 94.0
aircraft:
- id: uav1
  start:
    north_m: 526.72
    east_m: 856.96
    alt_m: 208.6
    airspeed_mps: 22.734
    heading_deg: 238.423
  target:
    north_m: -1027.85
    east_m: -1672.27
    alt_m: 208.6
  sensors:
  - radar
- id: uav2
  start:
    north_m: -519.02
    east_m: -763.96
    alt_m: 183.7
    airspeed_mps: 21.454
    heading_deg: 62.713
  target:
    north_m: 482.71
    east_m: 1177.98
    alt_m: 183.7
  sensors:
  - radar
