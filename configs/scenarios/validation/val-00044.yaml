format: fisra-scenario/1
name: val-00044
description: 'generated: head-on, cooperative, conflict'
duration_s: 100.7
aircraft:
- id: uav1
  start:
    north_m: -659.21
    east_m: -691.53
    alt_m: 208.67
    airspeed_mps: 18.667
    heading_deg: 46.371
  target:
    north_m: 817.99
    east_m: 858.09
    alt_m: 208.67
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1004.93
    east_m: 806.7
    alt_m: 211.03
    airspeed_mps: 29.546
    heading_deg: 220.848
  target:
    north_m: -906.97
    east_m: -846.4
    alt_m: 211.03
  sensors:
  - radar
  - adsb
