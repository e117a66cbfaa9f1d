format: fisra-scenario/1
name: val-00022
description: 'generated: crossing, noncooperative, conflict'
duration_s: 100.2
aircraft:
- id: uav1
  start:
    north_m: -900.29
    east_m: -841.02
    alt_m: 142.88
    airspeed_mps: 27.375
    heading_deg: 43.051
  target:
    north_m: 1062.66
    east_m: 992.71
    alt_m: 142.88
  sensors:
  - radar
- id: uav2
  start:
    north_m: -36.98
    east_m: -1214.46
    alt_m: 136.15
    airspeed_mps: 26.591
    heading_deg: 88.926
  target:
    north_m: 9.18
    east_m: 1248.46
    alt_m: 136.15
  sensors:
  - radar
  avoidance: false
  adsb_out: false
