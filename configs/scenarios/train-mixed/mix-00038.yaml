format: fisra-scenario/1
name: mix-00038
description: 'generated: vertical, radar+adsb vs adsb-out, conflict'
duration_s: 93.6
aircraft:
- id: uav1
  start:
    north_m: -530.63
    east_m: -1015.43
    alt_m: 255.76
    airspeed_mps: 28.129
    heading_deg: 62.41
  target:
    north_m: 679.11
    east_m: 1299.55
    alt_m: 255.76
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 184.8
    east_m: 1097.98
    alt_m: 314.6
    airspeed_mps: 27.427
    heading_deg: 261.152
  target:
    north_m: -204.93
    east_m: -1405.65
    alt_m: 213.68
  climb_max_mps: 1.052
  sensors:
  - radar
  avoidance: false
