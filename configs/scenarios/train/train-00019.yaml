format: fisra-scenario/1
name: train-00019
description: 'generated: converging, radar vs adsb-out/dark, symmetric conflict'
duration_s: 87.3
aircraft:
- id: uav1
  start:
    north_m: 512.18
    east_m: -559.07
    alt_m: 153.6
    airspeed_mps: 18.594
    heading_deg: 132.494
  target:
    north_m: -1135.83
    east_m: 1239.81
    alt_m: 153.6
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: 539.41
    east_m: 1710.14
    alt_m: 153.6
    airspeed_mps: 47.828
    heading_deg: 252.494
  target:
    north_m: -505.79
    east_m: -1603.56
    alt_m: 153.6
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
    north_m: -1760.62
    east_m: -390.12
    alt_m: 153.6
    airspeed_mps: 48.408
    heading_deg: 12.494
  target:
    north_m: 1641.62
    east_m: 363.75
    alt_m: 153.6
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
