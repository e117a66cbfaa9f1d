format: fisra-scenario/1
name: train-00021
description: 'generated: crossing, noncooperative, symmetric conflict'
duration_s: 105.8
aircraft:
- id: uav1
  start:
    north_m: 1101.69
    east_m: -570.23
    alt_m: 128.27
    airspeed_mps: 25.973
    heading_deg: 152.634
  target:
    north_m: -1030.74
    east_m: 533.51
    alt_m: 128.27
  sensors:
  - radar
- id: uav2
  start:
    north_m: -401.55
    east_m: -1173.73
    alt_m: 128.27
    airspeed_mps: 25.973
    heading_deg: 71.113
  target:
    north_m: 375.69
    east_m: 1098.14
    alt_m: 128.27
  sensors:
  - radar
  avoidance: false
  adsb_out: false
