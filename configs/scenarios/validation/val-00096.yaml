format: fisra-scenario/1
name: val-00096
description: 'generated: overtaking, radar-only, conflict'
duration_s: 85.4
aircraft:
- id: uav1
  start:
    north_m: 688.56
    east_m: 240.72
    alt_m: 244.99
    airspeed_mps: 18.468
    heading_deg: 199.269
  target:
    north_m: -1710.59
    east_m: -598.01
    alt_m: 244.99
  sensors:
  - radar
- id: uav2
  start:
    north_m: 829.13
    east_m: 165.73
    alt_m: 257.58
    airspeed_mps: 25.33
    heading_deg: 191.398
  target:
    north_m: -1023.98
    east_m: -207.87
    alt_m: 257.58
  sensors:
  - radar
