format: fisra-scenario/1
name: train-00034
description: 'generated: converging, adsb vs adsb-out/dark, conflict'
duration_s: 105.1
aircraft:
- id: uav1
  start:
    north_m: -913.51
    east_m: 871.97
    alt_m: 200.56
    airspeed_mps: 27.248
    heading_deg: 316.225
  target:
    north_m: 799.31
    east_m: -769.13
    alt_m: 200.56
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -635.55
    east_m: -1253.56
    alt_m: 180.86
    airspeed_mps: 28.049
    heading_deg: 63.075
  target:
    north_m: 896.26
    east_m: 1762.57
    alt_m: 180.86
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: 1101.2
    east_m: -638.29
    alt_m: 193.18
    airspeed_mps: 25.07
    heading_deg: 150.596
  target:
    north_m: -1654.17
    east_m: 914.55
    alt_m: 193.18
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav4
  start:
    north_m: 835.82
    east_m: 1105.91
    alt_m: 206.99
    airspeed_mps: 29.421
    heading_deg: 232.918
  target:
    north_m: -904.18
    east_m: -1196.31
    alt_m: 206.99
  sensors:
  - radar
  - adsb
  avoidance: false
