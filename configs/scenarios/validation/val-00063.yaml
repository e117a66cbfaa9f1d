format: fisra-scenario/1
name: val-00063
description: 'generated: crossing, radar+adsb vs adsb-out, conflict'
duration_s: 88.6
aircraft:
- id: uav1
  start:
    north_m: -909.01
    east_m: -286.98
    alt_m: 249.94
    airspeed_mps: 26.144
    heading_deg: 17.521
  target:
    north_m: 1083.28
    east_m: 342.0
    alt_m: 249.94
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -401.06
    east_m: 1814.1
    alt_m: 240.24
    airspeed_mps: 50.746
    heading_deg: 282.55
  target:
    north_m: 237.28
    east_m: -1053.36
    alt_m: 240.24
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
