format: fisra-scenario/1
name: mix-00104
description: 'generated: converging, adsb vs adsb-out/avoids+adsb-out, conflict'
duration_s: 92.4
aircraft:
- id: uav1
  start:
    north_m: -405.47
    east_m: 723.1
    alt_m: 274.01
    airspeed_mps: 18.531
    heading_deg: 300.449
  target:
    north_m: 710.71
    east_m: -1175.63
    alt_m: 274.01
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -927.36
    east_m: -466.61
    alt_m: 255.18
    airspeed_mps: 25.239
    heading_deg: 26.849
  target:
    north_m: 1752.97
    east_m: 890.18
    alt_m: 255.18
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: 623.29
    east_m: -761.73
    alt_m: 249.41
    airspeed_mps: 24.836
    heading_deg: 128.808
  target:
    north_m: -728.55
    east_m: 919.13
    alt_m: 249.41
  sensors:
  - adsb
  avoidance: false
- id: uav4
  start:
    north_m: 1575.64
    east_m: 1095.73
    alt_m: 251.31
    airspeed_mps: 44.33
    heading_deg: 214.805
  target:
    north_m: -1583.81
    east_m: -1100.52
    alt_m: 251.31
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
