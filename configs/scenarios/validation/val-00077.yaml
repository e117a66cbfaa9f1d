format: fisra-scenario/1
name: val-00077
description: 'generated: head-on, radar+adsb vs dark, conflict'
duration_s: 85.9
aircraft:
- id: uav1
  start:
    north_m: -653.78
    east_m: 317.78
    alt_m: 157.74
    airspeed_mps: 18.405
    heading_deg: 334.077
  target:
    north_m: 1241.47
    east_m: -603.44
    alt_m: 157.74
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1711.02
    east_m: -618.34
    alt_m: 168.88
    airspeed_mps: 52.783
    heading_deg: 162.541
  target:
    north_m: -1467.06
    east_m: 381.19
    alt_m: 168.88
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
