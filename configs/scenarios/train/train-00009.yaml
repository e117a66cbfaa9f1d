format: fisra-scenario/1
name: train-00009
description: 'generated: converging, cooperative, conflict'
duration_s: 100.6
aircraft:
- id: uav1
  start:
    north_m: -1090.33
    east_m: 546.69
    alt_m: 245.63
    airspeed_mps: 27.1
    heading_deg: 332.506
  target:
    north_m: 1194.8
    east_m: -642.57
    alt_m: 245.63
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -614.64
    east_m: -898.39
    alt_m: 227.42
    airspeed_mps: 24.046
    heading_deg: 55.644
  target:
    north_m: 569.23
    east_m: 833.45
    alt_m: 227.42
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: 985.12
    east_m: -725.36
    alt_m: 224.54
    airspeed_mps: 26.979
    heading_deg: 142.253
  target:
    north_m: -1122.84
    east_m: 906.62
    alt_m: 224.54
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: 763.44
    east_m: 787.57
    alt_m: 216.48
    airspeed_mps: 21.642
    heading_deg: 225.738
  target:
    north_m: -1379.75
    east_m: -1411.52
    alt_m: 216.48
  sensors:
  - radar
  - adsb
