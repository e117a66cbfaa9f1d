format: fisra-scenario/1
name: val-00090
description: 'generated: vertical, radar+adsb vs avoids, conflict'
duration_s: 89.7
aircraft:
- id: uav1
  start:
    north_m: -521.98
    east_m: 667.22
    alt_m: 219.76
    airspeed_mps: 20.806
    heading_deg: 308.037
  target:
    north_m: 934.69
    east_m: -1194.75
    alt_m: 219.76
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 941.92
    east_m: 553.64
    alt_m: 146.88
    airspeed_mps: 29.062
    heading_deg: 211.822
  target:
    north_m: -1312.8
    east_m: -845.56
    alt_m: 265.19
  climb_max_mps: 1.136
  sensors:
  - radar
  - adsb
  adsb_out: false
