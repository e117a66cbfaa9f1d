format: fisra-scenario/1
name: alone-gen-00003
description: 'generated: converging, radar vs adsb-out/avoids+adsb-out, conflict'
duration_s: 98.4
aircraft:
- id: uav1
  start:
    north_m: 1000.67
    east_m: 37.09
    alt_m: 263.73
    airspeed_mps: 21.675
    heading_deg: 182.19
  target:
    north_m: -1344.21
    east_m: -52.57
    alt_m: 263.73
  sensors:
  - radar
- id: uav2
  start:
    north_m: 123.71
    east_m: 1162.8
    alt_m: 251.1
    airspeed_mps: 25.972
    heading_deg: 263.907
  target:
    north_m: -155.21
    east_m: -1450.37
    alt_m: 251.1
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: -1078.5
    east_m: 174.72
    alt_m: 253.41
    airspeed_mps: 23.708
    heading_deg: 350.291
  target:
    north_m: 1671.59
    east_m: -295.83
    alt_m: 253.41
  sensors:
  - radar
  avoidance: false
- id: uav4
  start:
    north_m: -71.89
    east_m: -2332.76
    alt_m: 251.12
    airspeed_mps: 52.033
    heading_deg: 88.284
  target:
    north_m: 51.37
    east_m: 1780.68
    alt_m: 251.12
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
