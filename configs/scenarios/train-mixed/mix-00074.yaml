format: fisra-scenario/1
name: mix-00074
description: 'generated: converging, radar+adsb vs adsb-out/dark, conflict'
duration_s: 98.0
aircraft:
- id: uav1
  start:
    north_m: -745.49
    east_m: 576.59
    alt_m: 156.27
    airspeed_mps: 19.783
    heading_deg: 323.618
  target:
    north_m: 1091.83
    east_m: -777.09
    alt_m: 156.27
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -295.54
    east_m: -1295.42
    alt_m: 151.23
    airspeed_mps: 29.911
    heading_deg: 77.319
  target:
    north_m: 368.56
    east_m: 1656.09
    alt_m: 151.23
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: 1830.39
    east_m: 1015.77
    alt_m: 162.55
    airspeed_mps: 44.093
    heading_deg: 209.263
  target:
    north_m: -1370.32
    east_m: -777.68
    alt_m: 162.55
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
