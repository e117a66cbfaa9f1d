format: fisra-scenario/1
name: val-00061
description: 'generated: vertical, radar-only, conflict'
duration_s: 108.9
aircraft:
- id: uav1
  start:
    north_m: 417.38
    east_m: 1224.35
    alt_m: 250.76
    airspeed_mps: 24.066
    heading_deg: 251.176
  target:
    north_m: -605.01
    east_m: -1774.74
    alt_m: 250.76
  sensors:
  - radar
- id: uav2
  start:
    north_m: -1496.58
    east_m: 44.76
    alt_m: 380.55
    airspeed_mps: 28.514
    heading_deg: 359.913
  target:
    north_m: 1692.74
    east_m: 39.91
    alt_m: 171.28
  climb_max_mps: 1.987
  sensors:
  - radar
