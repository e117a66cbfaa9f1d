format: fisra-scenario/1
name: val-00093
description: 'generated: converging, radar+adsb vs adsb-out/avoids/dark, conflict'
duration_s: 95.0
aircraft:
- id: uav1
  start:
    north_m: -676.55
    east_m: 935.4
    alt_m: 257.98
    airspeed_mps: 26.639
    heading_deg: 307.353
  target:
    north_m: 1100.39
    east_m: -1392.73
    alt_m: 257.98
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -746.2
    east_m: -430.61
    alt_m: 262.4
    airspeed_mps: 18.863
    heading_deg: 30.26
  target:
    north_m: 1693.08
    east_m: 992.52
    alt_m: 262.4
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: 1496.62
    east_m: -1279.91
    alt_m: 261.23
    airspeed_mps: 40.913
    heading_deg: 139.439
  target:
    north_m: -1473.11
    east_m: 1261.92
    alt_m: 261.23
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav4
  start:
    north_m: 913.73
    east_m: 725.49
    alt_m: 272.17
    airspeed_mps: 27.258
    heading_deg: 218.444
  target:
    north_m: -1104.22
    east_m: -876.45
    alt_m: 272.17
  sensors:
  - radar
  - adsb
  adsb_out: false
