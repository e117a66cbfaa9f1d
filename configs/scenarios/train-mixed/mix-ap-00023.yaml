format: fisra-scenario/1
name: mix-ap-00023
description: 'generated: vertical, adsb vs dark, conflict'
duration_s: 86.2
aircraft:
- id: uav1
  start:
    north_m: -138.82
    east_m: -801.33
    alt_m: 225.86
    airspeed_mps: 21.181
    heading_deg: 80.172
  target:
    north_m: 293.58
    east_m: 1694.63
    alt_m: 225.86
  sensors:
  - adsb
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -425.61
    east_m: 925.49
    alt_m: 167.92
    airspeed_mps: 29.538
    heading_deg: 300.499
  target:
    north_m: 828.36
    east_m: -1203.37
    alt_m: 286.5
  climb_max_mps: 1.516
  sensors:
  - radar
  avoidance: false
  adsb_out: false
