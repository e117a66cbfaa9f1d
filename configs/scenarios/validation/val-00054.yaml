format: fisra-scenario/1
name: val-00054
description: 'generated: crossing, radar vs adsb-out, conflict'
duration_s: 90.5
aircraft:
- id: uav1
  start:
    north_m: -71.58
    east_m: 1075.31
    alt_m: 220.01
    airspeed_mps: 26.982
    heading_deg: 273.808
  target:
    north_m: 113.92
    east_m: -1711.31
    alt_m: 220.01
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: 814.41
    east_m: 1632.53
    alt_m: 216.93
    airspeed_mps: 43.999
    heading_deg: 245.866
  target:
    north_m: -736.55
    east_m: -1829.19
    alt_m: 216.93
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
