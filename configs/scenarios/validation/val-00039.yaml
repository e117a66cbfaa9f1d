format: fisra-scenario/1
name: val-00039
description: 'generated: converging, cooperative, conflict'
duration_s: 92.7
aircraft:
- id: uav1
  start:
    north_m: -825.98
    east_m: -549.73
    alt_m: 220.35
    airspeed_mps: 24.478
    heading_deg: 33.582
  target:
    north_m: 1098.99
    east_m: 728.34
    alt_m: 220.35
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 351.71
    east_m: -731.29
    alt_m: 218.61
    airspeed_mps: 20.078
    heading_deg: 116.184
  target:
    north_m: -621.82
    east_m: 1248.57
    alt_m: 218.61
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: 840.08
    east_m: 588.17
    alt_m: 226.88
    airspeed_mps: 24.486
    heading_deg: 216.711
  target:
    north_m: -1330.61
    east_m: -1030.49
    alt_m: 226.88
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: -631.22
    east_m: 832.82
    alt_m: 227.99
    airspeed_mps: 28.149
    heading_deg: 307.017
  target:
    north_m: 711.77
    east_m: -948.28
    alt_m: 227.99
  sensors:
  - radar
  - adsb
