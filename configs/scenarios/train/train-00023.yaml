format: fisra-scenario/1
name: train-00023
description: 'generated: converging, cooperative, conflict'
duration_s: 100.3
aircraft:
- id: uav1
  start:
    north_m: -716.75
    east_m: -774.92
    alt_m: 157.21
    airspeed_mps: 21.598
    heading_deg: 47.552
  target:
    north_m: 1219.73
    east_m: 1342.21
    alt_m: 157.21
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1353.71
    east_m: -253.56
    alt_m: 153.63
    airspeed_mps: 29.366
    heading_deg: 169.446
  target:
    north_m: -1926.45
    east_m: 357.55
    alt_m: 153.63
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: -397.72
    east_m: 915.01
    alt_m: 166.38
    airspeed_mps: 20.601
    heading_deg: 293.561
  target:
    north_m: 530.53
    east_m: -1213.57
    alt_m: 166.38
  sensors:
  - radar
  - adsb
