format: fisra-scenario/1
name: mix-00050
description: 'generated: head-on, radar+adsb vs adsb-out, conflict'
duration_s: 101.8
aircraft:
- id: uav1
  start:
    north_m: 231.72
    east_m: 1141.28
    alt_m: 181.1
    airspeed_mps: 24.092
    heading_deg: 258.523
  target:
    north_m: -342.59
    east_m: -1687.34
    alt_m: 181.1
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -303.5
    east_m: -1211.28
    alt_m: 169.35
    airspeed_mps: 27.347
    heading_deg: 79.026
  target:
    north_m: 196.09
    east_m: 1365.26
    alt_m: 169.35
  sensors:
  - adsb
  avoidance: false
