format: fisra-scenario/1
name: val-00035
description: 'generated: converging, noncooperative, conflict'
duration_s: 99.7
aircraft:
- id: uav1
  start:
    north_m: 262.71
    east_m: -1217.27
    alt_m: 210.05
    airspeed_mps: 29.273
    heading_deg: 101.868
  target:
    north_m: -235.11
    east_m: 1151.59
    alt_m: 210.05
  sensors:
  - radar
- id: uav2
  start:
    north_m: 872.58
    east_m: 457.16
    alt_m: 211.7
    airspeed_mps: 20.537
    heading_deg: 207.649
  target:
    north_m: -1114.36
    east_m: -583.73
    alt_m: 211.7
  sensors:
  - radar
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: -570.2
    east_m: 1173.45
    alt_m: 214.24
    airspeed_mps: 29.356
    heading_deg: 296.057
  target:
    north_m: 668.3
    east_m: -1359.48
    alt_m: 214.24
  sensors:
  - radar
  avoidance: false
  adsb_out: false
- id: uav4
  start:
    north_m: -1049.72
    east_m: -188.34
    alt_m: 230.24
    airspeed_mps: 23.293
    heading_deg: 10.065
  target:
    north_m: 1117.27
    east_m: 196.3
    alt_m: 230.24
  sensors:
  - radar
  avoidance: false
  adsb_out: false
