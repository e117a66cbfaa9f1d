format: fisra-scenario/1
name: mix-00049
description: 'generated: converging, radar+adsb vs adsb-out/avoids, conflict'
duration_s: 101.2
aircraft:
- id: uav1
  start:
    north_m: 663.56
    east_m: -1097.08
    alt_m: 267.97
    airspeed_mps: 27.114
    heading_deg: 120.899
  target:
    north_m: -910.75
    east_m: 1533.53
    alt_m: 267.97
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 889.55
    east_m: 898.44
    alt_m: 256.17
    airspeed_mps: 26.488
    heading_deg: 225.148
  target:
    north_m: -1364.87
    east_m: -1367.65
    alt_m: 256.17
  sensors:
  - adsb
  adsb_out: false
- id: uav3
  start:
    north_m: -2550.46
    east_m: 41.61
    alt_m: 266.23
    airspeed_mps: 57.806
    heading_deg: 359.012
  target:
    north_m: 1898.71
    east_m: -35.11
    alt_m: 266.23
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
