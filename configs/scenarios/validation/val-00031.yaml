format: fisra-scenario/1
name: val-00031
description: 'generated: head-on, radar+adsb vs adsb-out, conflict'
duration_s: 108.2
aircraft:
- id: uav1
  start:
    north_m: -309.42
    east_m: 1123.56
    alt_m: 270.34
    airspeed_mps: 21.103
    heading_deg: 285.397
  target:
    north_m: 498.38
    east_m: -1809.71
    alt_m: 270.34
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 168.38
    east_m: -1429.63
    alt_m: 253.11
    airspeed_mps: 29.098
    heading_deg: 98.241
  target:
    north_m: -245.72
    east_m: 1429.41
    alt_m: 253.11
  sensors:
  - radar
  - adsb
  avoidance: false
