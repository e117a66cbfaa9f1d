format: fisra-scenario/1
name: mix-00069
description: 'generated: converging, adsb vs adsb-out/avoids/dark, conflict'
duration_s: 94.8
aircraft:
- id: uav1
  start:
    north_m: 153.13
    east_m: 1177.19
    alt_m: 119.81
    airspeed_mps: 28.907
    heading_deg: 263.599
  target:
    north_m: -136.4
    east_m: -1403.42
    alt_m: 119.81
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -896.15
    east_m: 234.02
    alt_m: 116.9
    airspeed_mps: 20.46
    heading_deg: 345.477
  target:
    north_m: 1933.88
    east_m: -499.1
    alt_m: 116.9
  sensors:
  - radar
  adsb_out: false
- id: uav3
  start:
    north_m: -89.16
    east_m: -922.62
    alt_m: 132.05
    airspeed_mps: 21.077
    heading_deg: 83.479
  target:
    north_m: 167.11
    east_m: 1319.43
    alt_m: 132.05
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav4
  start:
    north_m: 1864.13
    east_m: -494.94
    alt_m: 120.45
    airspeed_mps: 40.493
    heading_deg: 165.259
  target:
    north_m: -1690.65
    east_m: 440.35
    alt_m: 120.45
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
  adsb_out: false
