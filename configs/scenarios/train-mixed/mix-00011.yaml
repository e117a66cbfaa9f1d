format: fisra-scenario/1
name: mix-00011
description: 'generated: crossing, adsb vs dark, conflict'
duration_s: 102.4
aircraft:
- id: uav1
  start:
    north_m: -941.48
    east_m: 290.98
    alt_m: 140.98
    airspeed_mps: 18.588
    heading_deg: 342.825
  target:
    north_m: 1419.96
    east_m: -438.86
    alt_m: 140.98
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -1595.36
    east_m: 1982.06
    alt_m: 135.61
    airspeed_mps: 58.756
    heading_deg: 310.142
  target:
    north_m: 967.79
    east_m: -1057.26
    alt_m: 135.61
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
