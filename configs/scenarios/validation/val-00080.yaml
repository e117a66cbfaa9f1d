format: fisra-scenario/1
name: val-00080
description: 'generated: vertical, cooperative, conflict'
duration_s: 85.7
aircraft:
- id: uav1
  start:
    north_m: 1063.41
    east_m: 158.9
    alt_m: 162.76
    airspeed_mps: 29.503
    heading_deg: 188.499
  target:
    north_m: -1766.07
    east_m: -263.89
    alt_m: 162.76
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 97.28
    east_m: 1115.87
    alt_m: 286.27
    airspeed_mps: 29.574
    heading_deg: 267.132
  target:
    north_m: -40.25
    east_m: -1629.55
    alt_m: 75.13
  climb_max_mps: 2.191
  sensors:
  - radar
  - adsb
