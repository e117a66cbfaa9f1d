format: fisra-scenario/1
name: val-00003
description: 'generated: converging, cooperative, conflict'
duration_s: 93.5
aircraft:
- id: uav1
  start:
    north_m: 1070.07
    east_m: 359.77
    alt_m: 215.58
    airspeed_mps: 28.022
    heading_deg: 198.526
  target:
    north_m: -1313.59
    east_m: -438.99
    alt_m: 215.58
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -396.03
    east_m: 857.85
    alt_m: 211.63
    airspeed_mps: 22.886
    heading_deg: 294.753
  target:
    north_m: 501.43
    east_m: -1088.58
    alt_m: 211.63
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: -850.22
    east_m: -86.74
    alt_m: 206.77
    airspeed_mps: 19.352
    heading_deg: 6.375
  target:
    north_m: 1011.62
    east_m: 121.28
    alt_m: 206.77
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: 368.71
    east_m: -930.85
    alt_m: 202.17
    airspeed_mps: 23.862
    heading_deg: 111.529
  target:
    north_m: -597.1
    east_m: 1517.32
    alt_m: 202.17
  sensors:
  - radar
  - adsb
