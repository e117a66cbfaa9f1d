format: fisra-scenario/1
name: train-00034
description: 'generated: crossing, cooperative, conflict'
duration_s: 107.9
aircraft:
- id: uav1
  start:
    north_m: 552.13
    east_m: -998.02
    alt_m: 221.09
    airspeed_mps: 21.263
    heading_deg: 118.953
  target:
    north_m: -673.08
    east_m: 1216.64
    alt_m: 221.09
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 263.29
    east_m: 1483.48
    alt_m: 232.69
    airspeed_mps: 29.84
    heading_deg: 264.214
  target:
    north_m: -35.61
    east_m: -1466.03
    alt_m: 232.69
  sensors:
  - radar
  - adsb
