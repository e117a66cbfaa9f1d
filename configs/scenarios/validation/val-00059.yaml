format: fisra-scenario/1
name: val-00059
description: 'generated: converging, radar+adsb vs adsb-out, conflict'
duration_s: 91.5
aircraft:
- id: uav1
  start:
    north_m: -160.61
    east_m: -1089.41
    alt_m: 196.38
    airspeed_mps: 26.756
    heading_deg: 83.848
  target:
    north_m: 150.36
    east_m: 1795.58
    alt_m: 196.38
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 2145.18
    east_m: 74.18
    alt_m: 191.21
    airspeed_mps: 55.623
    heading_deg: 182.072
  target:
    north_m: -1605.99
    east_m: -61.5
    alt_m: 191.21
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: -236.45
    east_m: 2161.37
    alt_m: 205.42
    airspeed_mps: 57.613
    heading_deg: 275.7
  target:
    north_m: 170.75
    east_m: -1918.37
    alt_m: 205.42
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
- id: uav4
  start:
    north_m: -864.9
    east_m: 104.89
    alt_m: 213.77
    airspeed_mps: 19.434
    heading_deg: 352.895
  target:
    north_m: 1396.78
    east_m: -177.03
    alt_m: 213.77
  sensors:
  - adsb
  avoidance: false
