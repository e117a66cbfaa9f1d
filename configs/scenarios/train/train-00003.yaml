format: fisra-scenario/1
name: train-00003
description: 'generated: overtaking, cooperative, conflict'
duration_s: 97.8
aircraft:
- id: uav1
  start:
    north_m: -371.23
    east_m: -833.14
    alt_m: 240.48
    airspeed_mps: 18.766
    heading_deg: 65.983
  target:
    north_m: 484.87
    east_m: 1088.19
    alt_m: 240.48
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -411.14
    east_m: -1231.46
    alt_m: 256.47
    airspeed_mps: 31.925
    heading_deg: 71.576
  target:
    north_m: 335.39
    east_m: 1009.57
    alt_m: 256.47
  sensors:
  - radar
  - adsb
