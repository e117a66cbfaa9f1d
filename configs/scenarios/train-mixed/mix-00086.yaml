format: fisra-scenario/1
name: mix-00086
description: 'generated: crossing, radar+adsb vs adsb-out, conflict'
duration_s: 107.9
aircraft:
- id: uav1
  start:
    north_m: 777.16
    east_m: -1210.88
    alt_m: 239.07
    airspeed_mps: 28.409
    heading_deg: 122.693
  target:
    north_m: -908.51
    east_m: 1415.53
    alt_m: 239.07
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 2477.08
    east_m: -466.35
    alt_m: 253.94
    airspeed_mps: 45.846
    heading_deg: 170.889
  target:
    north_m: -1138.28
    east_m: 113.45
    alt_m: 253.94
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
