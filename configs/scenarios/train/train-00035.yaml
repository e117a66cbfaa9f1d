format: fisra-scenario/1
name: train-00035
description: 'generated: head-on, adsb vs dark, conflict'
duration_s: 93.5
aircraft:
- id: uav1
  start:
    north_m: -870.41
    east_m: -682.82
    alt_m: 126.24
    airspeed_mps: 26.353
    heading_deg: 38.114
  target:
    north_m: 1316.45
    east_m: 1032.73
    alt_m: 126.24
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 749.27
    east_m: 459.49
    alt_m: 141.54
    airspeed_mps: 19.565
    heading_deg: 212.563
  target:
    north_m: -1385.58
    east_m: -903.85
    alt_m: 141.54
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
