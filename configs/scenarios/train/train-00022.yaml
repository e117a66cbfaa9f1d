format: fisra-scenario/1
name: train-00022
description: 'generated: overtaking, adsb vs adsb-out, conflict'
duration_s: 89.1
aircraft:
- id: uav1
  start:
    north_m: 621.12
    east_m: -564.18
    alt_m: 169.75
    airspeed_mps: 20.247
    heading_deg: 137.75
  target:
    north_m: -1428.34
    east_m: 1297.4
    alt_m: 169.75
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 812.33
    east_m: -992.12
    alt_m: 162.91
    airspeed_mps: 34.0
    heading_deg: 132.052
  target:
    north_m: -1312.27
    east_m: 1363.21
    alt_m: 162.91
  sensors:
  - adsb
  avoidance: false
