format: fisra-scenario/1
name: train-00058
description: 'generated: vertical, adsb vs adsb-out, conflict'
duration_s: 99.6
aircraft:
- id: uav1
  start:
    north_m: 261.64
    east_m: 1094.63
    alt_m: 238.05
    airspeed_mps: 24.637
    heading_deg: 256.557
  target:
    north_m: -341.27
    east_m: -1427.8
    alt_m: 238.05
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 995.02
    east_m: -10.02
    alt_m: 299.4
    airspeed_mps: 22.673
    heading_deg: 180.848
  target:
    north_m: -1033.6
    east_m: -40.04
    alt_m: 180.14
  climb_max_mps: 1.448
  sensors:
  - radar
  - adsb
  avoidance: false
