format: fisra-scenario/1
name: mix-ap-00007
description: 'generated: overtaking, radar vs dark, conflict'
duration_s: 100.2
aircraft:
- id: uav1
  start:
    north_m: 227.45
    east_m: 933.26
    alt_m: 259.22
    airspeed_mps: 18.526
    heading_deg: 256.303
  target:
    north_m: -472.52
    east_m: -1938.83
    alt_m: 259.22
  sensors:
  - radar
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 547.05
    east_m: 2185.84
    alt_m: 254.21
    airspeed_mps: 46.8
    heading_deg: 256.541
  target:
    north_m: -424.09
    east_m: -1872.1
    alt_m: 254.21
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  avoidance: false
  adsb_out: false
