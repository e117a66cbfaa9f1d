format: fisra-scenario/1
name: val-00066
description: 'generated: converging, noncooperative, conflict'
duration_s: 88.7
aircraft:
- id: uav1
  start:
    north_m: -1077.85
    east_m: 156.34
    alt_m: 197.43
    airspeed_mps: 29.911
    heading_deg: 352.436
  target:
    north_m: 1260.37
    east_m: -154.15
    alt_m: 197.43
  sensors:
  - radar
- id: uav2
  start:
    north_m: 53.14
    east_m: -878.36
    alt_m: 171.13
    airspeed_mps: 23.142
    heading_deg: 93.462
  target:
    north_m: -80.21
    east_m: 1325.79
    alt_m: 171.13
  sensors:
  - radar
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: 760.13
    east_m: 143.2
    alt_m: 195.57
    airspeed_mps: 18.233
    heading_deg: 191.73
  target:
    north_m: -1883.39
    east_m: -405.7
    alt_m: 195.57
  sensors:
  - radar
  avoidance: false
  adsb_out: false
- id: uav4
  start:
    north_m: -44.02
    east_m: 1044.17
    alt_m: 177.22
    airspeed_mps: 29.263
    heading_deg: 272.424
  target:
    north_m: 50.89
    east_m: -1198.29
    alt_m: 177.22
  sensors:
  - radar
  avoidance: false
  adsb_out: false
