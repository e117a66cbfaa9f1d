format: fisra-scenario/1
name: train-00016
description: 'generated: converging, cooperative, conflict'
duration_s: 103.8
aircraft:
- id: uav1
  start:
    north_m: -905.25
    east_m: 1050.8
    alt_m: 161.52
    airspeed_mps: 29.122
    heading_deg: 310.692
  target:
    north_m: 1056.64
    east_m: -1230.77
    alt_m: 161.52
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -945.27
    east_m: -408.62
    alt_m: 173.03
    airspeed_mps: 19.105
    heading_deg: 23.326
  target:
    north_m: 1493.19
    east_m: 642.85
    alt_m: 173.03
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: 767.36
    east_m: -1118.02
    alt_m: 183.28
    airspeed_mps: 27.442
    heading_deg: 124.777
  target:
    north_m: -1098.76
    east_m: 1569.24
    alt_m: 183.28
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: 805.77
    east_m: 585.46
    alt_m: 163.97
    airspeed_mps: 18.287
    heading_deg: 216.013
  target:
    north_m: -859.32
    east_m: -624.9
    alt_m: 163.97
  sensors:
  - radar
  - adsb
