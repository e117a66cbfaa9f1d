format: fisra-scenario/1
name: mix-ap-00006
description: 'generated: crossing, radar vs adsb-out, conflict'
duration_s: 87.3
aircraft:
- id: uav1
  start:
    north_m: 877.8
    east_m: -519.82
    alt_m: 203.14
    airspeed_mps: 27.223
    heading_deg: 149.367
  target:
    north_m: -1399.63
    east_m: 828.84
    alt_m: 203.14
  sensors:
  - radar
  adsb_out: false
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 1712.09
    east_m: 687.79
    alt_m: 203.79
    airspeed_mps: 51.614
    heading_deg: 203.115
  target:
    north_m: -910.13
    east_m: -431.48
    alt_m: 203.79
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
