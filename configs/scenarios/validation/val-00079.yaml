format: fisra-scenario/1
name: val-00079
description: 'generated: head-on, noncooperative, conflict'
duration_s: 92.6
aircraft:
- id: uav1
  start:
    north_m: -128.85
    east_m: -943.36
    alt_m: 254.16
    airspeed_mps: 23.779
    heading_deg: 82.222
  target:
    north_m: 151.5
    east_m: 1109.18
    alt_m: 254.16
  sensors:
  - radar
- id: uav2
  start:
    north_m: 233.86
    east_m: 815.2
    alt_m: 268.27
    airspeed_mps: 19.148
    heading_deg: 258.363
  target:
    north_m: -195.8
    east_m: -1271.02
    alt_m: 268.27
  sensors:
  - radar
  avoidance: false
  adsb_out: false
