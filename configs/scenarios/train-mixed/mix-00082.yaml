format: fisra-scenario/1
name: mix-00082
description: 'generated: overtaking, adsb vs adsb-out, conflict'
duration_s: 104.8
aircraft:
- id: uav1
  start:
    north_m: -1101.15
    east_m: 89.26
    alt_m: 161.99
    airspeed_mps: 21.595
    heading_deg: 355.366
  target:
    north_m: 1435.45
    east_m: -116.35
    alt_m: 161.99
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -1558.97
    east_m: 79.08
    alt_m: 148.46
    airspeed_mps: 34.0
    heading_deg: 357.155
  target:
    north_m: 898.75
    east_m: -43.06
    alt_m: 148.46
  sensors:
  - radar
  avoidance: false
