format: fisra-scenario/1
name: mix-00023
description: 'generated: vertical, adsb vs dark, conflict'
duration_s: 102.3
aircraft:
- id: uav1
  start:
    north_m: -453.32
    east_m: 1044.25
    alt_m: 165.05
    airspeed_mps: 23.537
    heading_deg: 293.466
  target:
    north_m: 622.43
    east_m: -1433.82
    alt_m: 165.05
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 725.6
    east_m: -1151.48
    alt_m: 63.46
    airspeed_mps: 28.336
    heading_deg: 123.502
  target:
    north_m: -1076.32
    east_m: 1570.73
    alt_m: 238.89
  climb_max_mps: 1.846
  sensors:
  - radar
  avoidance: false
  adsb_out: false
