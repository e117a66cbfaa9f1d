format: fisra-scenario/1
name: alone-gen-00007
description: 'generated: overtaking, radar+adsb vs adsb-out, conflict'
duration_s: 97.5
aircraft:
- id: uav1
  start:
    north_m: -681.97
    east_m: -598.35
    alt_m: 155.36
    airspeed_mps: 18.766
    heading_deg: 41.263
  target:
    north_m: 854.94
    east_m: 750.12
    alt_m: 155.36
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1689.01
    east_m: -1195.68
    alt_m: 134.8
    airspeed_mps: 42.003
    heading_deg: 35.954
  target:
    north_m: 1452.38
    east_m: 1082.83
    alt_m: 134.8
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
