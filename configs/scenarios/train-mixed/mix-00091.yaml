format: fisra-scenario/1
name: mix-00091
description: 'generated: crossing, radar vs dark, conflict'
duration_s: 91.4
aircraft:
- id: uav1
  start:
    north_m: 1067.09
    east_m: -303.23
    alt_m: 205.11
    airspeed_mps: 28.108
    heading_deg: 164.137
  target:
    north_m: -1446.73
    east_m: 411.11
    alt_m: 205.11
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: 217.53
    east_m: -1972.42
    alt_m: 222.65
    airspeed_mps: 53.05
    heading_deg: 97.033
  target:
    north_m: -153.49
    east_m: 1035.09
    alt_m: 222.65
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
