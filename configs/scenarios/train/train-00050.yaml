format: fisra-scenario/1
name: train-00050
description: 'generated: head-on, radar+adsb vs adsb-out, conflict'
duration_s: 101.0
aircraft:
- id: uav1
  start:
    north_m: 1132.23
    east_m: 500.59
    alt_m: 197.6
    airspeed_mps: 29.088
    heading_deg: 203.852
  target:
    north_m: -934.22
    east_m: -413.05
    alt_m: 197.6
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -1081.76
    east_m: -499.63
    alt_m: 179.96
    airspeed_mps: 27.508
    heading_deg: 27.377
  target:
    north_m: 899.35
    east_m: 526.28
    alt_m: 179.96
  sensors:
  - radar
  - adsb
  avoidance: false
