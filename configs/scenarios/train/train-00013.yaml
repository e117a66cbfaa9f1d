format: fisra-scenario/1
name: train-00013
description: 'generated: vertical, radar+adsb vs avoids, symmetric conflict'
duration_s: 85.8
aircraft:
- id: uav1
  start:
    north_m: -439.16
    east_m: -802.48
    alt_m: 249.19
    airspeed_mps: 26.314
    heading_deg: 61.31
  target:
    north_m: 558.67
    east_m: 1020.87
    alt_m: 249.19
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 314.22
    east_m: 859.13
    alt_m: 301.0
    airspeed_mps: 26.314
    heading_deg: 249.91
  target:
    north_m: -399.73
    east_m: -1092.94
    alt_m: 203.94
  climb_max_mps: 1.131
  sensors:
  - radar
  adsb_out: false
