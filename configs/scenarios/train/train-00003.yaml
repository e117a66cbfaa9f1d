format: fisra-scenario/1
name: train-00003
description: 'generated: vertical, radar+adsb vs dark, conflict'
duration_s: 103.0
aircraft:
- id: uav1
  start:
    north_m: -913.24
    east_m: -1094.52
    alt_m: 253.69
    airspeed_mps: 29.564
    heading_deg: 50.159
  target:
    north_m: 1213.86
    east_m: 1454.82
    alt_m: 253.69
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 971.92
    east_m: -382.73
    alt_m: 115.7
    airspeed_mps: 19.806
    heading_deg: 159.979
  target:
    north_m: -1326.61
    east_m: 454.81
    alt_m: 332.27
  climb_max_mps: 1.964
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
