format: fisra-scenario/1
name: mix-00094
description: 'generated: converging, adsb vs adsb-out, conflict'
duration_s: 99.8
aircraft:
- id: uav1
  start:
    north_m: 935.48
    east_m: 114.7
    alt_m: 142.4
    airspeed_mps: 18.584
    heading_deg: 184.798
  target:
    north_m: -1174.34
    east_m: -62.39
    alt_m: 142.4
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 13.88
    east_m: 1223.78
    alt_m: 134.11
    airspeed_mps: 26.565
    heading_deg: 269.341
  target:
    north_m: -16.66
    east_m: -1430.75
    alt_m: 134.11
  sensors:
  - radar
  avoidance: false
- id: uav3
  start:
    north_m: -2337.96
    east_m: 212.91
    alt_m: 125.03
    airspeed_mps: 54.351
    heading_deg: 355.916
  target:
    north_m: 1129.28
    east_m: -34.67
    alt_m: 125.03
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
- id: uav4
  start:
    north_m: -358.65
    east_m: -2097.82
    alt_m: 120.39
    airspeed_mps: 41.946
    heading_deg: 80.375
  target:
    north_m: 260.05
    east_m: 1550.42
    alt_m: 120.39
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
