format: fisra-scenario/1
name: val-00018
description: 'generated: vertical, cooperative, conflict'
duration_s: 93.1
aircraft:
- id: uav1
  start:
    north_m: 596.34
    east_m: -854.88
    alt_m: 244.65
    airspeed_mps: 24.265
    heading_deg: 124.899
  target:
    north_m: -1083.36
    east_m: 1553.04
    alt_m: 244.65
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -644.82
    east_m: 609.64
    alt_m: 313.67
    airspeed_mps: 21.089
    heading_deg: 323.024
  target:
    north_m: 1112.87
    east_m: -713.71
    alt_m: 186.92
  climb_max_mps: 1.443
  sensors:
  - radar
  - adsb
