format: fisra-scenario/1
name: mix-00006
description: 'generated: crossing, radar vs adsb-out, conflict'
duration_s: 97.4
aircraft:
- id: uav1
  start:
    north_m: 1194.72
    east_m: 240.52
    alt_m: 138.96
    airspeed_mps: 29.141
    heading_deg: 191.382
  target:
    north_m: -1248.8
    east_m: -251.4
    alt_m: 138.96
  sensors:
  - radar
- id: uav2
  start:
    north_m: 1374.25
    east_m: -1672.48
    alt_m: 126.85
    airspeed_mps: 50.614
    heading_deg: 130.614
  target:
    north_m: -773.73
    east_m: 832.33
    alt_m: 126.85
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
