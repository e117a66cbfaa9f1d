format: fisra-scenario/1
name: val-00044
description: 'generated: head-on, radar vs adsb-out, conflict'
duration_s: 109.6
aircraft:
- id: uav1
  start:
    north_m: 159.98
    east_m: -1077.01
    alt_m: 253.41
    airspeed_mps: 18.137
    heading_deg: 98.449
  target:
    north_m: -256.22
    east_m: 1724.88
    alt_m: 253.41
  sensors:
  - radar
- id: uav2
  start:
    north_m: -274.98
    east_m: 1197.33
    alt_m: 253.87
    airspeed_mps: 23.633
    heading_deg: 288.181
  target:
    north_m: 493.84
    east_m: -1143.7
    alt_m: 253.87
  sensors:
  - adsb
  avoidance: false
