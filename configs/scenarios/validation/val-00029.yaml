format: fisra-scenario/1
name: val-00029
description: 'generated: vertical, adsb-only, conflict'
duration_s: 95.6
aircraft:
- id: uav1
  start:
    north_m: 338.58
    east_m: -870.76
    alt_m: 233.21
    airspeed_mps: 20.409
    heading_deg: 111.248
  target:
    north_m: -603.03
    east_m: 1550.87
    alt_m: 233.21
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -424.99
    east_m: -826.18
    alt_m: 73.5
    airspeed_mps: 24.214
    heading_deg: 64.909
  target:
    north_m: 462.25
    east_m: 1068.67
    alt_m: 340.23
  climb_max_mps: 2.675
  sensors:
  - adsb
