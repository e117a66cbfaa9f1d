format: fisra-scenario/1
name: val-00023
description: 'generated: converging, radar+adsb vs dark, conflict'
duration_s: 99.7
aircraft:
- id: uav1
  start:
    north_m: 262.71
    east_m: -1217.27
    alt_m: 210.05
    airspeed_mps: 29.273
    heading_deg: 101.868
  target:
    north_m: -235.11
    east_m: 1151.59
    alt_m: 210.05
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 527.02
    east_m: 832.32
    alt_m: 211.7
    airspeed_mps: 20.537
    heading_deg: 237.649
  target:
    north_m: -673.28
    east_m: -1062.59
    alt_m: 211.7
  sensors:
  - radar
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: -2465.65
    east_m: 171.27
    alt_m: 214.24
    airspeed_mps: 58.927
    heading_deg: 356.057
  target:
    north_m: 1513.96
    east_m: -103.05
    alt_m: 214.24
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
  adsb_out: false
