format: fisra-scenario/1
name: val-00079
description: 'generated: crossing, cooperative, conflict'
duration_s: 94.4
aircraft:
- id: uav1
  start:
    north_m: 454.48
    east_m: 924.45
    alt_m: 203.36
    airspeed_mps: 23.677
    heading_deg: 243.821
  target:
    north_m: -766.34
    east_m: -1558.82
    alt_m: 203.36
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 599.58
    east_m: -532.64
    alt_m: 221.44
    airspeed_mps: 18.4
    heading_deg: 144.038
  target:
    north_m: -1550.1
    east_m: 1027.03
    alt_m: 221.44
  sensors:
  - radar
  - adsb
