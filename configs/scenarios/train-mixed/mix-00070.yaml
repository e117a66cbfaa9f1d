format: fisra-scenario/1
name: mix-00070
description: 'generated: head-on, adsb vs adsb-out, conflict'
duration_s: 103.1
aircraft:
- id: uav1
  start:
    north_m: -664.8
    east_m: -1164.46
    alt_m: 153.14
    airspeed_mps: 28.127
    heading_deg: 60.277
  target:
    north_m: 826.83
    east_m: 1448.26
    alt_m: 153.14
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 832.65
    east_m: 936.05
    alt_m: 140.74
    airspeed_mps: 25.628
    heading_deg: 232.217
  target:
    north_m: -966.73
    east_m: -1385.14
    alt_m: 140.74
  sensors:
  - radar
  avoidance: false
