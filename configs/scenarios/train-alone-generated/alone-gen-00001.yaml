format: fisra-scenario/1
name: alone-gen-00001
description: 'generated: crossing, radar+adsb vs adsb-out, conflict'
duration_s: 104.2
aircraft:
- id: uav1
  start:
    north_m: 1221.54
    east_m: 637.19
    alt_m: 186.18
    airspeed_mps: 27.623
    heading_deg: 207.548
  target:
    north_m: -1750.64
    east_m: -913.19
    alt_m: 186.18
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 51.25
    east_m: -2298.85
    alt_m: 190.27
    airspeed_mps: 42.979
    heading_deg: 93.191
  target:
    north_m: -182.19
    east_m: 1887.73
    alt_m: 190.27
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
