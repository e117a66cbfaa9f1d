format: fisra-scenario/1
name: val-00086
description: 'generated: vertical, adsb-only, conflict'
duration_s: 86.5
aircraft:
- id: uav1
  start:
    north_m: 730.1
    east_m: -707.48
    alt_m: 153.29
    airspeed_mps: 28.046
    heading_deg: 135.901
  target:
    north_m: -1070.21
    east_m: 1037.06
    alt_m: 153.29
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 371.76
    east_m: -663.94
    alt_m: 251.65
    airspeed_mps: 20.595
    heading_deg: 119.098
  target:
    north_m: -503.79
    east_m: 909.26
    alt_m: 79.63
  climb_max_mps: 1.842
  sensors:
  - adsb
