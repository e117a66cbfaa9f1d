format: fisra-scenario/1
name: alone-gen-00000
description: 'generated: overtaking, radar+adsb vs adsb-out, conflict'
duration_s: 86.1
aircraft:
- id: uav1
  start:
    north_m: 465.92
    east_m: 685.58
    alt_m: 248.39
    airspeed_mps: 21.835
    heading_deg: 235.8
  target:
    north_m: -934.91
    east_m: -1375.68
    alt_m: 248.39
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 598.36
    east_m: 977.09
    alt_m: 258.17
    airspeed_mps: 34.0
    heading_deg: 239.533
  target:
    north_m: -567.97
    east_m: -1005.56
    alt_m: 258.17
  sensors:
  - adsb
  avoidance: false
