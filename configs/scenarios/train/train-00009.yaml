format: fisra-scenario/1
name: train-00009
description: 'generated: head-on, cooperative, conflict'
duration_s: 94.8
aircraft:
- id: uav1
  start:
    north_m: -955.38
    east_m: -130.0
    alt_m: 275.95
    airspeed_mps: 22.747
    heading_deg: 7.749
  target:
    north_m: 1190.23
    east_m: 161.96
    alt_m: 275.95
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1270.59
    east_m: 14.28
    alt_m: 285.63
    airspeed_mps: 29.291
    heading_deg: 184.028
  target:
    north_m: -1975.82
    east_m: -214.3
    alt_m: 285.63
  sensors:
  - radar
  - adsb
