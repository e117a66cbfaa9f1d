format: fisra-scenario/1
name: val-00007
description: 'generated: crossing, radar vs dark, conflict'
duration_s: 95.6
aircraft:
- id: uav1
  start:
    north_m: 659.21
    east_m: 950.75
    alt_m: 167.27
    airspeed_mps: 26.131
    heading_deg: 235.264
  target:
    north_m: -1090.44
    east_m: -1572.69
    alt_m: 167.27
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: -1797.39
    east_m: 1216.94
    alt_m: 189.85
    airspeed_mps: 49.864
    heading_deg: 327.777
  target:
    north_m: 1479.89
    east_m: -848.72
    alt_m: 189.85
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
