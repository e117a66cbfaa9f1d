format: fisra-scenario/1
name: train-00002
description: 'generated: overtaking, radar+adsb vs adsb-out, conflict'
duration_s: 106.0
aircraft:
- id: uav1
  start:
    north_m: 650.0
    east_m: 870.51
    alt_m: 201.52
    airspeed_mps: 20.733
    heading_deg: 233.252
  target:
    north_m: -712.94
    east_m: -954.81
    alt_m: 201.52
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1409.61
    east_m: 2270.66
    alt_m: 214.17
    airspeed_mps: 55.742
    heading_deg: 239.478
  target:
    north_m: -860.2
    east_m: -1579.4
    alt_m: 214.17
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
