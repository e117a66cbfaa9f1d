format: fisra-scenario/1
name: val-00032
description: 'generated: crossing, radar vs adsb-out, conflict'
duration_s: 101.7
aircraft:
- id: uav1
  start:
    north_m: -879.03
    east_m: 766.78
    alt_m: 145.98
    airspeed_mps: 25.994
    heading_deg: 318.902
  target:
    north_m: 836.9
    east_m: -730.03
    alt_m: 145.98
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: -1133.4
    east_m: -349.86
    alt_m: 152.8
    airspeed_mps: 25.379
    heading_deg: 17.71
  target:
    north_m: 1194.94
    east_m: 393.63
    alt_m: 152.8
  sensors:
  - radar
  - adsb
  avoidance: false
