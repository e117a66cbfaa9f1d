format: fisra-scenario/1
name: val-00082
description: 'generated: crossing, noncooperative, conflict'
duration_s: 100.1
aircraft:
- id: uav1
  start:
    north_m: -453.49
    east_m: -1042.02
    alt_m: 134.64
    airspeed_mps: 23.504
    heading_deg: 66.481
  target:
    north_m: 794.08
    east_m: 1824.62
    alt_m: 134.64
  sensors:
  - radar
- id: uav2
  start:
    north_m: -972.63
    east_m: -473.09
    alt_m: 122.15
    airspeed_mps: 25.412
    heading_deg: 27.898
  target:
    north_m: 1584.99
    east_m: 880.97
    alt_m: 122.15
  sensors:
  - radar
  avoidance: false
  adsb_out: false
