format: fisra-scenario/1
name: val-00042
description: 'generated: converging, radar vs adsb-out/avoids/avoids+adsb-out, conflict'
duration_s: 99.2
aircraft:
- id: uav1
  start:
    north_m: 752.95
    east_m: -745.56
    alt_m: 154.69
    airspeed_mps: 23.192
    heading_deg: 135.932
  target:
    north_m: -984.39
    east_m: 936.18
    alt_m: 154.69
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: 1015.55
    east_m: 735.29
    alt_m: 145.34
    airspeed_mps: 28.514
    heading_deg: 215.95
  target:
    north_m: -1214.83
    east_m: -882.19
    alt_m: 145.34
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: -966.69
    east_m: 762.27
    alt_m: 147.26
    airspeed_mps: 26.856
    heading_deg: 321.473
  target:
    north_m: 1353.11
    east_m: -1084.77
    alt_m: 147.26
  sensors:
  - adsb
  adsb_out: false
- id: uav4
  start:
    north_m: -1925.49
    east_m: -1227.86
    alt_m: 133.43
    airspeed_mps: 50.81
    heading_deg: 32.488
  target:
    north_m: 1247.72
    east_m: 792.78
    alt_m: 133.43
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
