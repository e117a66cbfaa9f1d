format: fisra-scenario/1
name: mix-00118
description: 'generated: vertical, adsb vs adsb-out, conflict'
duration_s: 94.7
aircraft:
- id: uav1
  start:
    north_m: -53.32
    east_m: 1122.44
    alt_m: 229.14
    airspeed_mps: 25.827
    heading_deg: 272.72
  target:
    north_m: 87.41
    east_m: -1839.95
    alt_m: 229.14
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 2167.47
    east_m: -10.88
    alt_m: 332.6
    airspeed_mps: 54.21
    heading_deg: 182.103
  target:
    north_m: -1901.76
    east_m: -160.32
    alt_m: 137.72
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 2.285
  sensors:
  - radar
  avoidance: false
