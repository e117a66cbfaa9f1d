format: fisra-scenario/1
name: val-00038
description: 'generated: head-on, adsb-only, conflict'
duration_s: 102.8
aircraft:
- id: uav1
  start:
    north_m: 456.28
    east_m: -1121.16
    alt_m: 243.24
    airspeed_mps: 26.404
    heading_deg: 112.145
  target:
    north_m: -456.63
    east_m: 1122.03
    alt_m: 243.24
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -207.46
    east_m: 1210.94
    alt_m: 241.69
    airspeed_mps: 27.014
    heading_deg: 284.551
  target:
    north_m: 377.6
    east_m: -1043.06
    alt_m: 241.69
  sensors:
  - adsb
