format: fisra-scenario/1
name: mix-ap-00022
description: 'generated: overtaking, adsb vs adsb-out, conflict'
duration_s: 89.0
aircraft:
- id: uav1
  start:
    north_m: 33.25
    east_m: -788.48
    alt_m: 265.09
    airspeed_mps: 19.297
    heading_deg: 92.414
  target:
    north_m: -50.84
    east_m: 1205.73
    alt_m: 265.09
  sensors:
  - adsb
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -292.08
    east_m: -1914.76
    alt_m: 256.34
    airspeed_mps: 55.133
    heading_deg: 84.415
  target:
    north_m: -1.96
    east_m: 1051.9
    alt_m: 256.34
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
