format: fisra-scenario/1
name: val-00027
description: 'generated: converging, radar vs adsb-out/dark, conflict'
duration_s: 94.0
aircraft:
- id: uav1
  start:
    north_m: -1007.13
    east_m: -199.33
    alt_m: 216.8
    airspeed_mps: 25.432
    heading_deg: 10.182
  target:
    north_m: 1159.17
    east_m: 189.75
    alt_m: 216.8
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: 216.14
    east_m: -1154.77
    alt_m: 194.34
    airspeed_mps: 28.744
    heading_deg: 100.629
  target:
    north_m: -286.35
    east_m: 1522.65
    alt_m: 194.34
  sensors:
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: 2163.46
    east_m: 733.51
    alt_m: 192.03
    airspeed_mps: 58.643
    heading_deg: 198.488
  target:
    north_m: -1752.9
    east_m: -575.99
    alt_m: 192.03
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
- id: uav4
  start:
    north_m: -102.41
    east_m: 932.8
    alt_m: 203.02
    airspeed_mps: 21.715
    heading_deg: 276.23
  target:
    north_m: 148.22
    east_m: -1363.13
    alt_m: 203.02
  sensors:
  - radar
  avoidance: false
  adsb_out: false
