format: fisra-scenario/1
name: train-00047
description: 'generated: overtaking, adsb vs dark, conflict'
duration_s: 103.7
aircraft:
- id: uav1
  start:
    north_m: -1024.63
    east_m: -292.24
    alt_m: 273.45
    airspeed_mps: 21.001
    heading_deg: 15.919
  target:
    north_m: 1319.17
    east_m: 376.25
    alt_m: 273.45
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -2234.28
    east_m: -506.24
    alt_m: 276.84
    airspeed_mps: 42.635
    heading_deg: 13.456
  target:
    north_m: 1386.23
    east_m: 360.02
    alt_m: 276.84
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
