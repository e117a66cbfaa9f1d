format: fisra-scenario/1
name: val-00043
description: 'generated: vertical, adsb vs adsb-out, conflict'
duration_s: 107.1
aircraft:
- id: uav1
  start:
    north_m: -1151.66
    east_m: -698.65
    alt_m: 201.49
    airspeed_mps: 26.791
    heading_deg: 31.243
  target:
    north_m: 1375.83
    east_m: 834.63
    alt_m: 201.49
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -127.16
    east_m: 1186.34
    alt_m: 335.36
    airspeed_mps: 23.435
    heading_deg: 276.176
  target:
    north_m: 144.83
    east_m: -1327.18
    alt_m: 134.18
  climb_max_mps: 1.683
  sensors:
  - radar
  - adsb
  avoidance: false
