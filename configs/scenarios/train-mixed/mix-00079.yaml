format: fisra-scenario/1
name: mix-00079
description: 'generated: converging, radar vs avoids/dark, conflict'
duration_s: 88.7
aircraft:
- id: uav1
  start:
    north_m: 82.84
    east_m: -969.55
    alt_m: 236.49
    airspeed_mps: 24.656
    heading_deg: 94.509
  target:
    north_m: -133.53
    east_m: 1774.32
    alt_m: 236.49
  sensors:
  - radar
- id: uav2
  start:
    north_m: 733.64
    east_m: 768.39
    alt_m: 253.76
    airspeed_mps: 28.904
    heading_deg: 226.11
  target:
    north_m: -944.11
    east_m: -975.64
    alt_m: 253.76
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: -883.09
    east_m: 270.34
    alt_m: 239.29
    airspeed_mps: 23.138
    heading_deg: 343.155
  target:
    north_m: 1810.16
    east_m: -545.12
    alt_m: 239.29
  sensors:
  - radar
  adsb_out: false
