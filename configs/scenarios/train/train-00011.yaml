format: fisra-scenario/1
name: train-00011
description: 'generated: converging, cooperative, conflict'
duration_s: 105.2
aircraft:
- id: uav1
  start:
    north_m: 1031.71
    east_m: 156.43
    alt_m: 220.16
    airspeed_mps: 19.531
    heading_deg: 188.315
  target:
    north_m: -1210.58
    east_m: -171.3
    alt_m: 220.16
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -840.6
    east_m: 972.37
    alt_m: 229.6
    airspeed_mps: 25.262
    heading_deg: 310.957
  target:
    north_m: 1219.23
    east_m: -1400.82
    alt_m: 229.6
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: -335.87
    east_m: -1248.41
    alt_m: 214.48
    airspeed_mps: 27.393
    heading_deg: 74.86
  target:
    north_m: 327.54
    east_m: 1203.46
    alt_m: 214.48
  sensors:
  - radar
  - adsb
