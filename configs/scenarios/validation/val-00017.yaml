format: fisra-scenario/1
name: val-00017
description: 'generated: converging, noncooperative, conflict'
duration_s: 91.4
aircraft:
- id: uav1
  start:
    north_m: 387.97
    east_m: -808.77
    alt_m: 143.04
    airspeed_mps: 21.209
    heading_deg: 115.321
  target:
    north_m: -737.19
    east_m: 1569.24
    alt_m: 143.04
  sensors:
  - radar
- id: uav2
  start:
    north_m: 603.24
    east_m: 626.68
    alt_m: 140.16
    airspeed_mps: 20.178
    heading_deg: 226.193
  target:
    north_m: -1199.14
    east_m: -1252.38
    alt_m: 140.16
  sensors:
  - radar
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: -1035.44
    east_m: 204.35
    alt_m: 132.16
    airspeed_mps: 27.067
    heading_deg: 348.977
  target:
    north_m: 1342.55
    east_m: -258.87
    alt_m: 132.16
  sensors:
  - radar
  avoidance: false
  adsb_out: false
