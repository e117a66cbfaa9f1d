format: fisra-scenario/1
name: mix-00119
description: 'generated: converging, adsb vs adsb-out/avoids+adsb-out/dark, conflict'
duration_s: 108.1
aircraft:
- id: uav1
  start:
    north_m: 697.24
    east_m: -799.57
    alt_m: 268.63
    airspeed_mps: 18.052
    heading_deg: 131.549
  target:
    north_m: -978.64
    east_m: 1091.38
    alt_m: 268.63
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 1837.44
    east_m: 1824.29
    alt_m: 263.79
    airspeed_mps: 49.575
    heading_deg: 224.785
  target:
    north_m: -897.02
    east_m: -889.72
    alt_m: 263.79
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: -987.07
    east_m: 794.94
    alt_m: 255.73
    airspeed_mps: 24.311
    heading_deg: 321.366
  target:
    north_m: 1271.97
    east_m: -1010.65
    alt_m: 255.73
  sensors:
  - radar
- id: uav4
  start:
    north_m: -897.59
    east_m: -892.89
    alt_m: 245.63
    airspeed_mps: 24.833
    heading_deg: 44.825
  target:
    north_m: 795.91
    east_m: 790.3
    alt_m: 245.63
  sensors:
  - adsb
  avoidance: false
