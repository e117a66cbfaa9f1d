format: fisra-scenario/1
name: train-00010
description: 'generated: overtaking, noncooperative, conflict'
duration_s: 92.7
aircraft:
- id: uav1
  start:
    north_m: 851.83
    east_m: -63.17
    alt_m: 183.29
    airspeed_mps: 19.439
    heading_deg: 175.759
  target:
    north_m: -1377.2
    east_m: 102.13
    alt_m: 183.29
  sensors:
  - radar
- id: uav2
  start:
    north_m: 1298.36
    east_m: -71.99
    alt_m: 168.35
    airspeed_mps: 31.506
    heading_deg: 180.791
  target:
    north_m: -1311.82
    east_m: -108.02
    alt_m: 168.35
  sensors:
  - radar
  avoidance: false
  adsb_out: false
