format: fisra-scenario/1
name: val-00021
description: 'generated: overtaking, radar+adsb vs adsb-out, conflict'
duration_s: 108.6
aircraft:
- id: uav1
  start:
    north_m: -1107.33
    east_m: -296.49
    alt_m: 127.09
    airspeed_mps: 21.246
    heading_deg: 14.99
  target:
    north_m: 1244.15
    east_m: 333.13
    alt_m: 127.09
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -2523.54
    east_m: -229.78
    alt_m: 140.52
    airspeed_mps: 46.424
    heading_deg: 7.115
  target:
    north_m: 1677.44
    east_m: 294.57
    alt_m: 140.52
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
