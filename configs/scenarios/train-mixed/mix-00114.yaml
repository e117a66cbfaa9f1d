format: fisra-scenario/1
name: mix-00114
description: 'generated: converging, radar vs adsb-out/avoids+adsb-out, conflict'
duration_s: 102.2
aircraft:
- id: uav1
  start:
    north_m: -611.25
    east_m: 1035.56
    alt_m: 122.71
    airspeed_mps: 24.741
    heading_deg: 300.19
  target:
    north_m: 895.02
    east_m: -1553.56
    alt_m: 122.71
  sensors:
  - radar
- id: uav2
  start:
    north_m: -1036.03
    east_m: -747.77
    alt_m: 122.8
    airspeed_mps: 28.532
    heading_deg: 35.86
  target:
    north_m: 1071.94
    east_m: 775.9
    alt_m: 122.8
  sensors:
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: 616.36
    east_m: -801.1
    alt_m: 140.81
    airspeed_mps: 19.372
    heading_deg: 126.865
  target:
    north_m: -1082.48
    east_m: 1464.41
    alt_m: 140.81
  sensors:
  - adsb
- id: uav4
  start:
    north_m: 749.93
    east_m: 770.14
    alt_m: 136.47
    airspeed_mps: 22.865
    heading_deg: 225.761
  target:
    north_m: -717.45
    east_m: -736.73
    alt_m: 136.47
  sensors:
  - radar
  avoidance: false
