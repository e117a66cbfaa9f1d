format: fisra-scenario/1
name: val-00077
description: 'generated: head-on, adsb-only, conflict'
duration_s: 102.1
aircraft:
- id: uav1
  start:
    north_m: -932.32
    east_m: -850.56
    alt_m: 257.95
    airspeed_mps: 26.488
    heading_deg: 42.374
  target:
    north_m: 1253.0
    east_m: 1143.12
    alt_m: 257.95
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 701.81
    east_m: 869.9
    alt_m: 255.88
    airspeed_mps: 23.165
    heading_deg: 231.918
  target:
    north_m: -922.71
    east_m: -1203.29
    alt_m: 255.88
  sensors:
  - adsb
