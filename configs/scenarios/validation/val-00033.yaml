format: fisra-scenario/1
name: val-00033
description: 'generated: head-on, cooperative, conflict'
duration_s: 95.8
aircraft:
- id: uav1
  start:
    north_m: -869.18
    east_m: 112.86
    alt_m: 186.93
    airspeed_mps: 18.361
    heading_deg: 352.602
  target:
    north_m: 1357.02
    east_m: -176.2
    alt_m: 186.93
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1052.4
    east_m: -22.39
    alt_m: 203.14
    airspeed_mps: 23.492
    heading_deg: 179.726
  target:
    north_m: -1842.46
    east_m: -8.56
    alt_m: 203.14
  sensors:
  - radar
  - adsb
