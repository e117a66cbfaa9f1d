format: fisra-scenario/1
name: val-00045
description: 'generated: head-on, radar+adsb vs avoids, conflict'
duration_s: 108.0
aircraft:
- id: uav1
  start:
    north_m: -1043.75
    east_m: 834.78
    alt_m: 209.31
    airspeed_mps: 28.376
    heading_deg: 321.348
  target:
    north_m: 795.9
    east_m: -636.55
    alt_m: 209.31
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 902.49
    east_m: -920.67
    alt_m: 191.67
    airspeed_mps: 24.115
    heading_deg: 136.569
  target:
    north_m: -1438.01
    east_m: 1295.0
    alt_m: 191.67
  sensors:
  - radar
  - adsb
  adsb_out: false
