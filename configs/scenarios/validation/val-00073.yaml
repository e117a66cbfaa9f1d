format: fisra-scenario/1
name: val-00073
description: 'generated: vertical, cooperative, conflict'
duration_s: 88.6
aircraft:
- id: uav1
  start:
    north_m: 186.14
    east_m: -769.14
    alt_m: 136.89
    airspeed_mps: 19.655
    heading_deg: 103.605
  target:
    north_m: -290.32
    east_m: 1199.59
    alt_m: 136.89
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -127.31
    east_m: 833.67
    alt_m: 38.17
    airspeed_mps: 20.997
    heading_deg: 283.131
  target:
    north_m: 429.34
    east_m: -1552.63
    alt_m: 208.12
  climb_max_mps: 1.781
  sensors:
  - radar
  - adsb
