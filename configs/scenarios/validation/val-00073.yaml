format: fisra-scenario/1
name: val-00073
description: 'generated: converging, radar+adsb vs adsb-out, conflict'
duration_s: 101.2
aircraft:
- id: uav1
  start:
    north_m: -493.0
    east_m: 956.94
    alt_m: 249.72
    airspeed_mps: 22.19
    heading_deg: 297.909
  target:
    north_m: 760.06
    east_m: -1408.8
    alt_m: 249.72
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -802.75
    east_m: -471.9
    alt_m: 258.99
    airspeed_mps: 18.295
    heading_deg: 30.367
  target:
    north_m: 1080.59
    east_m: 631.58
    alt_m: 258.99
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: 480.79
    east_m: -933.97
    alt_m: 272.18
    airspeed_mps: 21.016
    heading_deg: 118.305
  target:
    north_m: -902.14
    east_m: 1633.83
    alt_m: 272.18
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav4
  start:
    north_m: 2433.95
    east_m: 910.91
    alt_m: 263.64
    airspeed_mps: 59.885
    heading_deg: 200.45
  target:
    north_m: -1538.49
    east_m: -570.33
    alt_m: 263.64
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
