format: fisra-scenario/1
name: val-00016
description: 'generated: converging, adsb vs adsb-out, conflict'
duration_s: 85.3
aircraft:
- id: uav1
  start:
    north_m: -899.91
    east_m: -379.09
    alt_m: 278.62
    airspeed_mps: 28.367
    heading_deg: 22.92
  target:
    north_m: 1146.17
    east_m: 486.06
    alt_m: 278.62
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 531.63
    east_m: -651.14
    alt_m: 265.82
    airspeed_mps: 21.9
    heading_deg: 129.262
  target:
    north_m: -1264.31
    east_m: 1546.0
    alt_m: 265.82
  sensors:
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: 808.79
    east_m: 389.79
    alt_m: 268.72
    airspeed_mps: 26.267
    heading_deg: 205.303
  target:
    north_m: -1001.43
    east_m: -466.01
    alt_m: 268.72
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav4
  start:
    north_m: -844.51
    east_m: 1430.25
    alt_m: 267.02
    airspeed_mps: 43.936
    heading_deg: 300.568
  target:
    north_m: 528.3
    east_m: -894.05
    alt_m: 267.02
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
