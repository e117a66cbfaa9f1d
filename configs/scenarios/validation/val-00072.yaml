format: fisra-scenario/1
name: val-00072
description: 'generated: converging, cooperative, conflict'
duration_s: 105.6
aircraft:
- id: uav1
  start:
    north_m: 830.9
    east_m: 1070.81
    alt_m: 227.74
    airspeed_mps: 26.932
    heading_deg: 232.023
  target:
    north_m: -1126.05
    east_m: -1436.04
    alt_m: 227.74
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -778.72
    east_m: 808.8
    alt_m: 240.79
    airspeed_mps: 21.562
    heading_deg: 313.909
  target:
    north_m: 1032.28
    east_m: -1072.53
    alt_m: 240.79
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: -1104.62
    east_m: -748.67
    alt_m: 242.67
    airspeed_mps: 26.756
    heading_deg: 34.205
  target:
    north_m: 1418.42
    east_m: 966.3
    alt_m: 242.67
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: 982.54
    east_m: -911.84
    alt_m: 221.14
    airspeed_mps: 29.43
    heading_deg: 137.134
  target:
    north_m: -816.68
    east_m: 758.14
    alt_m: 221.14
  sensors:
  - radar
  - adsb
