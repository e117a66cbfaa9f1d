format: fisra-scenario/1
name: val-00095
description: 'generated: head-on, adsb vs adsb-out, conflict'
duration_s: 96.4
aircraft:
- id: uav1
  start:
    north_m: 735.01
    east_m: -869.99
    alt_m: 224.72
    airspeed_mps: 25.897
    heading_deg: 130.193
  target:
    north_m: -1073.47
    east_m: 1270.6
    alt_m: 224.72
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -790.92
    east_m: 870.15
    alt_m: 237.81
    airspeed_mps: 29.464
    heading_deg: 314.912
  target:
    north_m: 793.14
    east_m: -718.79
    alt_m: 237.81
  sensors:
  - radar
  - adsb
  avoidance: false
