format: fisra-scenario/1
name: mix-00003
description: 'generated: vertical, radar+adsb vs dark, conflict'
duration_s: 109.1
aircraft:
- id: uav1
  start:
    north_m: -1148.55
    east_m: -832.27
    alt_m: 128.72
    airspeed_mps: 27.496
    heading_deg: 35.928
  target:
    north_m: 1349.39
    east_m: 977.81
    alt_m: 128.72
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -464.11
    east_m: 2416.24
    alt_m: 353.76
    airspeed_mps: 43.23
    heading_deg: 283.331
  target:
    north_m: 439.54
    east_m: -1397.38
    alt_m: 60.0
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 2.962
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
