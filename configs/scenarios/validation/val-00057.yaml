format: fisra-scenario/1
name: val-00057
description: 'generated: head-on, cooperative, conflict'
duration_s: 107.1
aircraft:
- id: uav1
  start:
    north_m: -108.34
    east_m: -1161.25
    alt_m: 184.58
    airspeed_mps: 22.907
    heading_deg: 84.67
  target:
    north_m: 110.81
    east_m: 1187.74
    alt_m: 184.58
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 82.62
    east_m: 1440.33
    alt_m: 207.18
    airspeed_mps: 28.383
    heading_deg: 267.852
  target:
    north_m: -39.99
    east_m: -1828.58
    alt_m: 207.18
  sensors:
  - radar
  - adsb
