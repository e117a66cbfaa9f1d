format: fisra-scenario/1
name: mix-00010
description: 'generated: head-on, adsb vs adsb-out, conflict'
duration_s: 110.0
aircraft:
- id: uav1
  start:
    north_m: -1133.42
    east_m: -144.7
    alt_m: 200.26
    airspeed_mps: 20.43
    heading_deg: 7.275
  target:
    north_m: 1230.62
    east_m: 157.1
    alt_m: 200.26
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 2548.38
    east_m: 185.15
    alt_m: 185.4
    airspeed_mps: 44.389
    heading_deg: 186.059
  target:
    north_m: -1719.41
    east_m: -267.86
    alt_m: 185.4
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
