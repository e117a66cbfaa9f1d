format: fisra-scenario/1
name: val-00050
description: 'generated: crossing, radar+adsb vs dark, conflict'
duration_s: 88.4
aircraft:
- id: uav1
  start:
    north_m: -407.1
    east_m: -689.23
    alt_m: 155.76
    airspeed_mps: 19.742
    heading_deg: 59.431
  target:
    north_m: 785.76
    east_m: 1330.3
    alt_m: 155.76
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -240.57
    east_m: 691.98
    alt_m: 136.31
    airspeed_mps: 19.267
    heading_deg: 297.029
  target:
    north_m: 685.77
    east_m: -1123.8
    alt_m: 136.31
  sensors:
  - radar
  avoidance: false
  adsb_out: false
