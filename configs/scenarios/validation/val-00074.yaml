format: fisra-scenario/1
name: val-00074
description: 'generated: converging, radar+adsb vs avoids/dark, conflict'
duration_s: 100.0
aircraft:
- id: uav1
  start:
    north_m: -796.32
    east_m: -900.75
    alt_m: 148.34
    airspeed_mps: 26.879
    heading_deg: 49.355
  target:
    north_m: 913.47
    east_m: 1090.92
    alt_m: 148.34
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1886.85
    east_m: -1085.1
    alt_m: 157.6
    airspeed_mps: 44.997
    heading_deg: 149.887
  target:
    north_m: -1279.79
    east_m: 751.47
    alt_m: 157.6
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: -276.18
    east_m: 963.61
    alt_m: 140.99
    airspeed_mps: 22.018
    heading_deg: 286.504
  target:
    north_m: 340.54
    east_m: -1117.91
    alt_m: 140.99
  sensors:
  - radar
  - adsb
  adsb_out: false
