format: fisra-scenario/1
name: mix-00000
description: 'generated: head-on, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 85.1
aircraft:
- id: uav1
  start:
    north_m: 326.42
    east_m: -772.07
    alt_m: 265.67
    airspeed_mps: 23.259
    heading_deg: 112.918
  target:
    north_m: -548.58
    east_m: 1297.53
    alt_m: 265.67
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -139.61
    east_m: 991.15
    alt_m: 254.98
    airspeed_mps: 27.812
    heading_deg: 284.783
  target:
    north_m: 499.26
    east_m: -1429.79
    alt_m: 254.98
  sensors:
  - radar
