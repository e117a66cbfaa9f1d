format: fisra-scenario/1
name: val-00070
description: 'generated: converging, adsb vs adsb-out/dark, conflict'
duration_s: 91.4
aircraft:
- id: uav1
  start:
    north_m: 571.32
    east_m: 691.74
    alt_m: 251.04
    airspeed_mps: 22.537
    heading_deg: 227.785
  target:
    north_m: -745.31
    east_m: -759.53
    alt_m: 251.04
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -1132.21
    east_m: 1514.29
    alt_m: 271.32
    airspeed_mps: 44.726
    heading_deg: 306.806
  target:
    north_m: 1103.14
    east_m: -1473.12
    alt_m: 271.32
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: -855.33
    east_m: -674.78
    alt_m: 258.24
    airspeed_mps: 27.289
    heading_deg: 38.641
  target:
    north_m: 1208.19
    east_m: 974.91
    alt_m: 258.24
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav4
  start:
    north_m: 1386.8
    east_m: -1237.16
    alt_m: 252.75
    airspeed_mps: 45.188
    heading_deg: 138.233
  target:
    north_m: -1293.68
    east_m: 1156.65
    alt_m: 252.75
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
