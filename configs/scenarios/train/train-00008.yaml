format: fisra-scenario/1
name: train-00008
description: 'generated: converging, radar-only, conflict'
duration_s: 99.9
aircraft:
- id: uav1
  start:
    north_m: 999.42
    east_m: 546.73
    alt_m: 255.81
    airspeed_mps: 24.073
    heading_deg: 207.485
  target:
    north_m: -1594.66
    east_m: -802.83
    alt_m: 255.81
  sensors:
  - radar
- id: uav2
  start:
    north_m: -783.61
    east_m: 577.48
    alt_m: 267.6
    airspeed_mps: 19.789
    heading_deg: 323.052
  target:
    north_m: 1580.72
    east_m: -1200.8
    alt_m: 267.6
  sensors:
  - radar
- id: uav3
  start:
    north_m: -84.63
    east_m: -959.15
    alt_m: 277.24
    airspeed_mps: 19.494
    heading_deg: 85.496
  target:
    north_m: 128.25
    east_m: 1743.23
    alt_m: 277.24
  sensors:
  - radar
