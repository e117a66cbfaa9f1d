format: fisra-scenario/1
name: mix-00117
description: 'generated: overtaking, adsb vs avoids, conflict'
duration_s: 97.2
aircraft:
- id: uav1
  start:
    north_m: 801.77
    east_m: -530.7
    alt_m: 251.89
    airspeed_mps: 21.568
    heading_deg: 146.499
  target:
    north_m: -865.23
    east_m: 572.7
    alt_m: 251.89
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 1266.72
    east_m: -634.19
    alt_m: 269.84
    airspeed_mps: 31.733
    heading_deg: 155.824
  target:
    north_m: -1360.28
    east_m: 545.1
    alt_m: 269.84
  sensors:
  - radar
  adsb_out: false
