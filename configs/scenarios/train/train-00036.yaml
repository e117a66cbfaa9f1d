format: fisra-scenario/1
name: train-00036
description: 'generated: crossing, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 85.9
aircraft:
- id: uav1
  start:
    north_m: 625.53
    east_m: 505.41
    alt_m: 148.96
    airspeed_mps: 21.03
    heading_deg: 218.937
  target:
    north_m: -1354.57
    east_m: -1094.46
    alt_m: 148.96
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 452.77
    east_m: -658.35
    alt_m: 126.05
    airspeed_mps: 21.426
    heading_deg: 126.308
  target:
    north_m: -1132.46
    east_m: 1499.01
    alt_m: 126.05
  sensors:
  - adsb
