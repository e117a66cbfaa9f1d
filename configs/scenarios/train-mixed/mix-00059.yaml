format: fisra-scenario/1
name: mix-00059
description: 'generated: converging, adsb vs adsb-out/dark, conflict'
duration_s: 93.4
aircraft:
- id: uav1
  start:
    north_m: -866.08
    east_m: -668.98
    alt_m: 263.47
    airspeed_mps: 28.649
    heading_deg: 37.282
  target:
    north_m: 818.83
    east_m: 613.72
    alt_m: 263.47
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 377.14
    east_m: -762.19
    alt_m: 249.04
    airspeed_mps: 19.454
    heading_deg: 116.375
  target:
    north_m: -726.67
    east_m: 1463.83
    alt_m: 249.04
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: 1771.9
    east_m: 1311.85
    alt_m: 260.42
    airspeed_mps: 57.752
    heading_deg: 216.938
  target:
    north_m: -1201.8
    east_m: -923.94
    alt_m: 260.42
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav4
  start:
    north_m: -589.18
    east_m: 844.42
    alt_m: 252.46
    airspeed_mps: 25.004
    heading_deg: 304.907
  target:
    north_m: 802.89
    east_m: -1150.52
    alt_m: 252.46
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
