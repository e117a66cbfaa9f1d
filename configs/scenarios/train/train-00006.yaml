format: fisra-scenario/1
name: train-00006
description: 'generated: crossing, radar vs adsb-out, symmetric conflict'
duration_s: 104.8
aircraft:
- id: uav1
  start:
    north_m: -426.93
    east_m: -1071.02
    alt_m: 241.48
    airspeed_mps: 24.004
    heading_deg: 68.267
  target:
    north_m: 398.83
    east_m: 1000.52
    alt_m: 241.48
  sensors:
  - radar
- id: uav2
  start:
    north_m: 1058.55
    east_m: -456.98
    alt_m: 241.48
    airspeed_mps: 24.004
    heading_deg: 156.65
  target:
    north_m: -988.87
    east_m: 426.9
    alt_m: 241.48
  sensors:
  - adsb
  avoidance: false
