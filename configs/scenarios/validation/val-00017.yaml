format: fisra-scenario/1
name: val-00017
description: 'generated: crossing, radar+adsb vs dark, conflict'
duration_s: 91.4
aircraft:
- id: uav1
  start:
    north_m: -955.49
    east_m: 284.9
    alt_m: 163.61
    airspeed_mps: 25.775
    heading_deg: 343.397
  target:
    north_m: 1143.36
    east_m: -340.92
    alt_m: 163.61
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 812.35
    east_m: 146.49
    alt_m: 149.56
    airspeed_mps: 19.13
    heading_deg: 194.04
  target:
    north_m: -1775.78
    east_m: -500.74
    alt_m: 149.56
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
