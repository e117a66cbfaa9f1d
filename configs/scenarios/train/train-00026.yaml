format: fisra-scenario/1
name: train-00026
description: 'generated: converging, cooperative, conflict'
duration_s: 88.4
aircraft:
- id: uav1
  start:
    north_m: -223.36
    east_m: -778.22
    alt_m: 219.63
    airspeed_mps: 20.652
    heading_deg: 76.019
  target:
    north_m: 253.76
    east_m: 1138.11
    alt_m: 219.63
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 774.67
    east_m: 382.99
    alt_m: 216.67
    airspeed_mps: 21.75
    heading_deg: 207.303
  target:
    north_m: -1186.48
    east_m: -629.36
    alt_m: 216.67
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: -641.36
    east_m: 538.62
    alt_m: 194.02
    airspeed_mps: 19.947
    heading_deg: 319.011
  target:
    north_m: 1269.81
    east_m: -1122.11
    alt_m: 194.02
  sensors:
  - radar
  - adsb
