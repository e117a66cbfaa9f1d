format: fisra-scenario/1
name: mix-00045
description: 'generated: head-on, adsb vs avoids, conflict'
duration_s: 96.1
aircraft:
- id: uav1
  start:
    north_m: -150.74
    east_m: -915.26
    alt_m: 172.95
    airspeed_mps: 20.716
    heading_deg: 80.648
  target:
    north_m: 180.0
    east_m: 1092.94
    alt_m: 172.95
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 77.17
    east_m: 980.16
    alt_m: 160.68
    airspeed_mps: 22.134
    heading_deg: 265.905
  target:
    north_m: -95.36
    east_m: -1429.62
    alt_m: 160.68
  sensors:
  - radar
  adsb_out: false
