format: fisra-scenario/1
name: mix-ap-00018
description: 'generated: vertical, radar vs adsb-out, conflict'
duration_s: 98.3
aircraft:
- id: uav1
  start:
    north_m: 695.77
    east_m: 782.69
    alt_m: 243.92
    airspeed_mps: 23.169
    heading_deg: 228.364
  target:
    north_m: -925.02
    east_m: -1040.57
    alt_m: 243.92
  sensors:
  - radar
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 574.33
    east_m: -633.91
    alt_m: 97.84
    airspeed_mps: 18.318
    heading_deg: 136.56
  target:
    north_m: -1188.47
    east_m: 1035.43
    alt_m: 334.19
  climb_max_mps: 2.257
  sensors:
  - radar
  avoidance: false
