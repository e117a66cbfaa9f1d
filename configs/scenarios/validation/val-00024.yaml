format: fisra-scenario/1
name: val-00024
description: 'generated: head-on, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 108.5
aircraft:
- id: uav1
  start:
    north_m: 932.99
    east_m: -1074.72
    alt_m: 240.24
    airspeed_mps: 27.738
    heading_deg: 130.962
  target:
    north_m: -1114.69
    east_m: 1284.02
    alt_m: 240.24
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -650.41
    east_m: 897.56
    alt_m: 253.76
    airspeed_mps: 19.322
    heading_deg: 310.357
  target:
    north_m: 1198.86
    east_m: -1278.67
    alt_m: 253.76
  sensors:
  - radar
  - adsb
