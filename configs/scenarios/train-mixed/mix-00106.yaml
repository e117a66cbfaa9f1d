format: fisra-scenario/1
name: mix-00106
description: 'generated: crossing, adsb vs adsb-out, conflict'
duration_s: 95.2
aircraft:
- id: uav1
  start:
    north_m: -700.39
    east_m: -859.0
    alt_m: 272.54
    airspeed_mps: 26.024
    heading_deg: 50.808
  target:
    north_m: 974.92
    east_m: 1195.7
    alt_m: 272.54
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -2029.56
    east_m: -181.67
    alt_m: 258.17
    airspeed_mps: 48.753
    heading_deg: 7.158
  target:
    north_m: 1060.68
    east_m: 206.4
    alt_m: 258.17
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
