format: fisra-scenario/1
name: train-00031
description: 'generated: crossing, cooperative, conflict'
duration_s: 93.2
aircraft:
- id: uav1
  start:
    north_m: -934.39
    east_m: -231.13
    alt_m: 234.72
    airspeed_mps: 22.895
    heading_deg: 13.894
  target:
    north_m: 1428.34
    east_m: 353.32
    alt_m: 234.72
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 734.97
    east_m: -742.47
    alt_m: 244.4
    airspeed_mps: 23.819
    heading_deg: 136.565
  target:
    north_m: -1369.2
    east_m: 1249.77
    alt_m: 244.4
  sensors:
  - radar
  - adsb
