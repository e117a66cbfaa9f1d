format: fisra-scenario/1
name: train-00035
description: 'generated: head-on, radar-only, conflict'
duration_s: 90.5
aircraft:
- id: uav1
  start:
    north_m: 1060.01
    east_m: 237.38
    alt_m: 176.22
    airspeed_mps: 29.404
    heading_deg: 192.623
  target:
    north_m: -1134.55
    east_m: -254.08
    alt_m: 176.22
  sensors:
  - radar
- id: uav2
  start:
    north_m: -820.52
    east_m: -216.41
    alt_m: 163.05
    airspeed_mps: 20.715
    heading_deg: 17.887
  target:
    north_m: 1270.35
    east_m: 458.38
    alt_m: 163.05
  sensors:
  - radar
