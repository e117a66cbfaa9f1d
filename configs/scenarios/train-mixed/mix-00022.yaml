format: fisra-scenario/1
name: mix-00022
description: 'generated: overtaking, adsb vs adsb-out, conflict'
duration_s: 91.8
aircraft:
- id: uav1
  start:
    north_m: 145.92
    east_m: 823.14
    alt_m: 144.83
    airspeed_mps: 19.634
    heading_deg: 259.947
  target:
    north_m: -193.85
    east_m: -1093.49
    alt_m: 144.83
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 354.65
    east_m: 1929.77
    alt_m: 141.05
    airspeed_mps: 47.895
    heading_deg: 260.56
  target:
    north_m: -254.97
    east_m: -1736.88
    alt_m: 141.05
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
