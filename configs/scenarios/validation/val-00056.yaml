format: fisra-scenario/1
name: val-00056
description: 'generated: converging, cooperative, conflict'
duration_s: 102.1
aircraft:
- id: uav1
  start:
    north_m: -1167.31
    east_m: -491.48
    alt_m: 179.1
    airspeed_mps: 27.591
    heading_deg: 22.924
  target:
    north_m: 1299.78
    east_m: 551.86
    alt_m: 179.1
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 599.18
    east_m: -1111.73
    alt_m: 188.05
    airspeed_mps: 29.031
    heading_deg: 118.324
  target:
    north_m: -470.23
    east_m: 872.41
    alt_m: 188.05
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: 1018.49
    east_m: 707.21
    alt_m: 188.36
    airspeed_mps: 27.594
    heading_deg: 214.082
  target:
    north_m: -1013.7
    east_m: -667.77
    alt_m: 188.36
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: -814.41
    east_m: 987.57
    alt_m: 188.32
    airspeed_mps: 27.34
    heading_deg: 309.476
  target:
    north_m: 1023.38
    east_m: -1243.77
    alt_m: 188.32
  sensors:
  - radar
  - adsb
