format: fisra-scenario/1
name: mix-00085
description: 'generated: head-on, radar+adsb vs avoids, conflict'
duration_s: 106.6
aircraft:
- id: uav1
  start:
    north_m: 1287.66
    east_m: -184.89
    alt_m: 228.21
    airspeed_mps: 26.4
    heading_deg: 171.829
  target:
    north_m: -1411.05
    east_m: 202.61
    alt_m: 228.21
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -1261.8
    east_m: 457.82
    alt_m: 222.71
    airspeed_mps: 28.394
    heading_deg: 342.339
  target:
    north_m: 1127.24
    east_m: -302.83
    alt_m: 222.71
  sensors:
  - radar
  - adsb
  adsb_out: false
