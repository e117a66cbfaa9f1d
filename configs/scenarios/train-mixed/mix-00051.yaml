format: fisra-scenario/1
name: mix-00051
description: 'generated: crossing, radar+adsb vs dark, conflict'
duration_s: 102.4
aircraft:
- id: uav1
  start:
    north_m: -1091.95
    east_m: 454.28
    alt_m: 236.26
    airspeed_mps: 25.699
    heading_deg: 337.412
  target:
    north_m: 1140.82
    east_m: -474.61
    alt_m: 236.26
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1417.34
    east_m: -1818.25
    alt_m: 250.08
    airspeed_mps: 45.188
    heading_deg: 129.686
  target:
    north_m: -1140.75
    east_m: 1264.51
    alt_m: 250.08
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
