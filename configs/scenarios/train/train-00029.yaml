format: fisra-scenario/1
name: train-00029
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
    north_m: -327.59
    east_m: -876.75
    alt_m: 183.7
    airspeed_mps: 21.454
    heading_deg: 62.713
  target:
    north_m: 674.15
    east_m: 1065.19
    alt_m: 183.7
  sensors:
  - radar
