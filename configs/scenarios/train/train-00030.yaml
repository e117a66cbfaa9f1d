format: fisra-scenario/1
name: train-00030
description: 'generated: crossing, noncooperative, conflict'
duration_s: 98.5
aircraft:
- id: uav1
  start:
    north_m: -948.78
    east_m: 90.23
    alt_m: 262.04
    airspeed_mps: 19.656
    heading_deg: 354.567
  target:
    north_m: 1528.02
    east_m: -145.32
    alt_m: 262.04
  sensors:
  - radar
- id: uav2
  start:
    north_m: 907.16
    east_m: 479.87
    alt_m: 257.43
    airspeed_mps: 23.091
    heading_deg: 212.529
  target:
    north_m: -1190.29
    east_m: -857.85
    alt_m: 257.43
  sensors:
  - radar
  avoidance: false
  adsb_out: false
