format: fisra-scenario/1
name: val-00061
description: 'generated: converging, radar+adsb vs adsb-out/dark, conflict'
duration_s: 107.8
aircraft:
- id: uav1
  start:
    north_m: 50.37
    east_m: 1129.2
    alt_m: 134.8
    airspeed_mps: 20.738
    heading_deg: 269.442
  target:
    north_m: 26.35
    east_m: -1339.35
    alt_m: 134.8
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1863.85
    east_m: -1504.97
    alt_m: 132.7
    airspeed_mps: 41.457
    heading_deg: 38.593
  target:
    north_m: 982.17
    east_m: 766.38
    alt_m: 132.7
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
- id: uav3
  start:
    north_m: 1206.36
    east_m: -225.68
    alt_m: 157.21
    airspeed_mps: 24.099
    heading_deg: 168.896
  target:
    north_m: -957.49
    east_m: 199.0
    alt_m: 157.21
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
