format: fisra-scenario/1
name: mix-00078
description: 'generated: vertical, radar vs adsb-out, conflict'
duration_s: 88.7
aircraft:
- id: uav1
  start:
    north_m: -305.15
    east_m: 833.49
    alt_m: 164.58
    airspeed_mps: 22.063
    heading_deg: 290.108
  target:
    north_m: 625.13
    east_m: -1707.48
    alt_m: 164.58
  sensors:
  - radar
- id: uav2
  start:
    north_m: -913.58
    east_m: 159.21
    alt_m: 251.35
    airspeed_mps: 22.569
    heading_deg: 351.511
  target:
    north_m: 1530.76
    east_m: -205.61
    alt_m: 77.87
  climb_max_mps: 2.168
  sensors:
  - adsb
  avoidance: false
