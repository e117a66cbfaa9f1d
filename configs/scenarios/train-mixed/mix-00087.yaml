format: fisra-scenario/1
name: mix-00087
description: 'generated: overtaking, radar+adsb vs dark, conflict'
duration_s: 95.9
aircraft:
- id: uav1
  start:
    north_m: 292.32
    east_m: -835.79
    alt_m: 196.75
    airspeed_mps: 18.75
    heading_deg: 109.278
  target:
    north_m: -419.77
    east_m: 1200.19
    alt_m: 196.75
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 690.41
    east_m: -1992.15
    alt_m: 187.94
    airspeed_mps: 47.589
    heading_deg: 112.323
  target:
    north_m: -713.4
    east_m: 1426.85
    alt_m: 187.94
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
