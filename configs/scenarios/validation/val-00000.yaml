format: fisra-scenario/1
name: val-00000
description: 'generated: crossing, radar+adsb vs dark, conflict'
duration_s: 91.9
aircraft:
- id: uav1
  start:
    north_m: -959.1
    east_m: 432.1
    alt_m: 225.19
    airspeed_mps: 25.598
    heading_deg: 335.747
  target:
    north_m: 1534.52
    east_m: -691.34
    alt_m: 225.19
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -1311.68
    east_m: -1763.13
    alt_m: 207.69
    airspeed_mps: 59.349
    heading_deg: 54.937
  target:
    north_m: 732.87
    east_m: 1149.96
    alt_m: 207.69
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
