format: fisra-scenario/1
name: train-00059
description: 'generated: converging, adsb vs adsb-out/avoids+adsb-out/dark, conflict'
duration_s: 103.4
aircraft:
- id: uav1
  start:
    north_m: 450.56
    east_m: 951.49
    alt_m: 127.26
    airspeed_mps: 20.743
    heading_deg: 246.479
  target:
    north_m: -557.95
    east_m: -1365.65
    alt_m: 127.26
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -1851.84
    east_m: 1360.61
    alt_m: 112.75
    airspeed_mps: 41.159
    heading_deg: 323.648
  target:
    north_m: 1563.0
    east_m: -1152.65
    alt_m: 112.75
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: -786.02
    east_m: -960.95
    alt_m: 113.05
    airspeed_mps: 25.815
    heading_deg: 51.129
  target:
    north_m: 973.08
    east_m: 1221.37
    alt_m: 113.05
  sensors:
  - radar
- id: uav4
  start:
    north_m: 2165.53
    east_m: -1086.39
    alt_m: 111.79
    airspeed_mps: 51.975
    heading_deg: 153.261
  target:
    north_m: -1440.51
    east_m: 730.32
    alt_m: 111.79
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
