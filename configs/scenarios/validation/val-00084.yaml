format: fisra-scenario/1
name: val-00084
description: 'generated: crossing, adsb vs adsb-out, conflict'
duration_s: 99.6
aircraft:
- id: uav1
  start:
    north_m: 795.8
    east_m: -744.3
    alt_m: 251.66
    airspeed_mps: 24.305
    heading_deg: 136.915
  target:
    north_m: -888.61
    east_m: 831.11
    alt_m: 251.66
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -534.99
    east_m: -1068.61
    alt_m: 258.17
    airspeed_mps: 28.728
    heading_deg: 66.841
  target:
    north_m: 588.73
    east_m: 1558.36
    alt_m: 258.17
  sensors:
  - radar
  - adsb
  avoidance: false
