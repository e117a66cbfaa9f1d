format: fisra-scenario/1
name: val-00015
description: 'generated: converging, radar vs adsb-out/dark, conflict'
duration_s: 98.6
aircraft:
- id: uav1
  start:
    north_m: 640.76
    east_m: 690.09
    alt_m: 231.89
    airspeed_mps: 19.561
    heading_deg: 226.996
  target:
    north_m: -809.75
    east_m: -865.17
    alt_m: 231.89
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: -856.44
    east_m: 536.09
    alt_m: 226.93
    airspeed_mps: 21.384
    heading_deg: 327.934
  target:
    north_m: 1436.66
    east_m: -900.47
    alt_m: 226.93
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: -1356.41
    east_m: -1655.61
    alt_m: 239.54
    airspeed_mps: 44.037
    heading_deg: 50.751
  target:
    north_m: 1139.26
    east_m: 1399.07
    alt_m: 239.54
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
- id: uav4
  start:
    north_m: 1926.52
    east_m: -1390.18
    alt_m: 233.77
    airspeed_mps: 54.965
    heading_deg: 144.188
  target:
    north_m: -1523.57
    east_m: 1099.17
    alt_m: 233.77
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
