format: fisra-scenario/1
name: val-00057
description: 'generated: crossing, radar+adsb vs dark, conflict'
duration_s: 90.4
aircraft:
- id: uav1
  start:
    north_m: 803.13
    east_m: 151.36
    alt_m: 190.07
    airspeed_mps: 19.275
    heading_deg: 190.673
  target:
    north_m: -1452.58
    east_m: -273.76
    alt_m: 190.07
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 835.52
    east_m: -576.12
    alt_m: 189.59
    airspeed_mps: 25.778
    heading_deg: 146.842
  target:
    north_m: -1720.34
    east_m: 1093.7
    alt_m: 189.59
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
