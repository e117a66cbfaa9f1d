format: fisra-scenario/1
name: train-00013
description: 'generated: head-on, cooperative, conflict'
duration_s: 98.4
aircraft:
- id: uav1
  start:
    north_m: 335.62
    east_m: -1114.69
    alt_m: 192.17
    airspeed_mps: 28.14
    heading_deg: 106.757
  target:
    north_m: -294.83
    east_m: 979.2
    alt_m: 192.17
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -308.3
    east_m: 1176.64
    alt_m: 214.87
    airspeed_mps: 29.265
    heading_deg: 290.099
  target:
    north_m: 493.22
    east_m: -1013.7
    alt_m: 214.87
  sensors:
  - radar
  - adsb
