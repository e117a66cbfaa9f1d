format: fisra-scenario/1
name: mix-ap-00014
description: 'generated: converging, radar+adsb vs adsb-out, conflict'
duration_s: 87.8
aircraft:
- id: uav1
  start:
    north_m: -318.08
    east_m: -889.45
    alt_m: 218.95
    airspeed_mps: 25.517
    heading_deg: 70.027
  target:
    north_m: 457.83
    east_m: 1245.46
    alt_m: 218.95
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 836.92
    east_m: 184.18
    alt_m: 217.12
    airspeed_mps: 21.633
    heading_deg: 192.037
  target:
    north_m: -1883.89
    east_m: -395.98
    alt_m: 217.12
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: -923.33
    east_m: 1567.36
    alt_m: 189.78
    airspeed_mps: 49.343
    heading_deg: 300.835
  target:
    north_m: 842.53
    east_m: -1390.78
    alt_m: 189.78
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
