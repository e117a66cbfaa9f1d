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
    north_m: 855.57
    east_m: 151.85
    alt_m: 257.58
    airspeed_mps: 25.33
    heading_deg: 191.398
  target:
    north_m: -997.55
    east_m: -221.75
    alt_m: 257.58
  sensors:
  - radar
