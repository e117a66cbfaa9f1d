format: fisra-scenario/1
name: mix-00112
description: 'generated: overtaking, radar vs avoids+adsb-out, conflict'
duration_s: 99.7
aircraft:
- id: uav1
  start:
    north_m: -329.71
    east_m: -887.28
    alt_m: 135.01
    airspeed_mps: 18.743
    heading_deg: 69.615
  target:
    north_m: 511.29
    east_m: 1375.95
    alt_m: 135.01
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: -251.2
    east_m: -1193.06
    alt_m: 123.34
    airspeed_mps: 25.379
    heading_deg: 78.371
  target:
    north_m: 265.92
    east_m: 1319.69
    alt_m: 123.34
  sensors:
  - radar
  - adsb
