format: fisra-scenario/1
name: val-00053
description: 'generated: converging, noncooperative, conflict'
duration_s: 94.1
aircraft:
- id: uav1
  start:
    north_m: -337.04
    east_m: -810.89
    alt_m: 280.58
    airspeed_mps: 19.396
    heading_deg: 67.231
  target:
    north_m: 601.95
    east_m: 1426.24
    alt_m: 280.58
  sensors:
  - radar
- id: uav2
  start:
    north_m: 991.71
    east_m: 103.49
    alt_m: 279.4
    airspeed_mps: 22.292
    heading_deg: 186.326
  target:
    north_m: -1794.22
    east_m: -205.38
    alt_m: 279.4
  sensors:
  - radar
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: -799.43
    east_m: 659.2
    alt_m: 260.92
    airspeed_mps: 23.426
    heading_deg: 320.244
  target:
    north_m: 1433.66
    east_m: -1198.46
    alt_m: 260.92
  sensors:
  - radar
  avoidance: false
  adsb_out: false
