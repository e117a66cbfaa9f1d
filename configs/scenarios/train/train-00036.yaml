format: fisra-scenario/1
name: train-00036
description: 'generated: head-on, noncooperative, conflict'
duration_s: 107.6
aircraft:
- id: uav1
  start:
    north_m: -898.23
    east_m: -568.6
    alt_m: 257.85
    airspeed_mps: 18.451
    heading_deg: 32.335
  target:
    north_m: 1287.62
    east_m: 815.1
    alt_m: 257.85
  sensors:
  - radar
- id: uav2
  start:
    north_m: 981.31
    east_m: 491.31
    alt_m: 279.61
    airspeed_mps: 19.229
    heading_deg: 212.38
  target:
    north_m: -1508.24
    east_m: -1087.37
    alt_m: 279.61
  sensors:
  - radar
  avoidance: false
  adsb_out: false
