format: fisra-scenario/1
name: val-00037
description: 'generated: converging, cooperative, conflict'
duration_s: 89.5
aircraft:
- id: uav1
  start:
    north_m: -60.7
    east_m: -884.05
    alt_m: 157.83
    airspeed_mps: 22.155
    heading_deg: 88.054
  target:
    north_m: 20.11
    east_m: 1493.74
    alt_m: 157.83
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 937.06
    east_m: -45.31
    alt_m: 143.36
    airspeed_mps: 23.384
    heading_deg: 177.296
  target:
    north_m: -1863.78
    east_m: 86.97
    alt_m: 143.36
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: -136.74
    east_m: 1072.31
    alt_m: 141.11
    airspeed_mps: 27.86
    heading_deg: 276.664
  target:
    north_m: 176.56
    east_m: -1609.2
    alt_m: 141.11
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: -1000.02
    east_m: -227.96
    alt_m: 165.71
    airspeed_mps: 24.413
    heading_deg: 13.323
  target:
    north_m: 1673.77
    east_m: 405.25
    alt_m: 165.71
  sensors:
  - radar
  - adsb
