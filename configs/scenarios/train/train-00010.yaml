format: fisra-scenario/1
name: train-00010
description: 'generated: vertical, cooperative, conflict'
duration_s: 94.5
aircraft:
- id: uav1
  start:
    north_m: 1045.81
    east_m: -188.63
    alt_m: 200.61
    airspeed_mps: 26.979
    heading_deg: 169.775
  target:
    north_m: -1000.68
    east_m: 180.49
    alt_m: 200.61
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 42.37
    east_m: -982.32
    alt_m: 47.04
    airspeed_mps: 23.313
    heading_deg: 92.543
  target:
    north_m: -59.15
    east_m: 1303.74
    alt_m: 313.01
  climb_max_mps: 2.81
  sensors:
  - radar
  - adsb
