format: fisra-scenario/1
name: mix-ap-00010
description: 'generated: head-on, adsb vs adsb-out, conflict'
duration_s: 110.0
aircraft:
- id: uav1
  start:
    north_m: 765.48
    east_m: -1079.76
    alt_m: 198.28
    airspeed_mps: 24.697
    heading_deg: 125.334
  target:
    north_m: -999.89
    east_m: 1410.42
    alt_m: 198.28
  sensors:
  - adsb
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -1644.9
    east_m: 1971.67
    alt_m: 185.85
    airspeed_mps: 45.088
    heading_deg: 309.968
  target:
    north_m: 1173.4
    east_m: -1390.89
    alt_m: 185.85
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
