format: fisra-scenario/1
name: val-00094
description: 'generated: crossing, radar+adsb vs adsb-out, conflict'
duration_s: 92.2
aircraft:
- id: uav1
  start:
    north_m: 625.53
    east_m: 739.7
    alt_m: 239.92
    airspeed_mps: 24.042
    heading_deg: 229.781
  target:
    north_m: -837.73
    east_m: -990.64
    alt_m: 239.92
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -336.05
    east_m: 1903.5
    alt_m: 257.55
    airspeed_mps: 46.471
    heading_deg: 280.378
  target:
    north_m: 200.05
    east_m: -1023.84
    alt_m: 257.55
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
