format: fisra-scenario/1
name: mix-00009
description: 'generated: converging, adsb vs avoids/dark, conflict'
duration_s: 88.0
aircraft:
- id: uav1
  start:
    north_m: -51.27
    east_m: -980.11
    alt_m: 154.72
    airspeed_mps: 27.941
    heading_deg: 89.772
  target:
    north_m: -43.19
    east_m: 1048.28
    alt_m: 154.72
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 703.91
    east_m: 422.82
    alt_m: 158.5
    airspeed_mps: 21.153
    heading_deg: 210.852
  target:
    north_m: -1194.43
    east_m: -711.18
    alt_m: 158.5
  sensors:
  - radar
  adsb_out: false
- id: uav3
  start:
    north_m: -1418.31
    east_m: 930.73
    alt_m: 164.37
    airspeed_mps: 41.768
    heading_deg: 327.288
  target:
    north_m: 1294.35
    east_m: -811.58
    alt_m: 164.37
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
