format: fisra-scenario/1
name: train-00045
description: 'generated: head-on, adsb vs avoids, conflict'
duration_s: 108.8
aircraft:
- id: uav1
  start:
    north_m: -141.04
    east_m: -1127.09
    alt_m: 251.93
    airspeed_mps: 20.202
    heading_deg: 82.867
  target:
    north_m: 211.56
    east_m: 1690.58
    alt_m: 251.93
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 187.31
    east_m: 1119.98
    alt_m: 268.39
    airspeed_mps: 20.854
    heading_deg: 263.24
  target:
    north_m: -87.34
    east_m: -1196.96
    alt_m: 268.39
  sensors:
  - radar
  - adsb
  adsb_out: false
