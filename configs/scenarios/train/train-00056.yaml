format: fisra-scenario/1
name: train-00056
description: 'generated: crossing, adsb vs avoids+adsb-out, conflict'
duration_s: 103.7
aircraft:
- id: uav1
  start:
    north_m: -1001.05
    east_m: -685.23
    alt_m: 236.72
    airspeed_mps: 25.704
    heading_deg: 34.392
  target:
    north_m: 1076.68
    east_m: 737.01
    alt_m: 236.72
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 699.59
    east_m: 823.61
    alt_m: 245.87
    airspeed_mps: 22.674
    heading_deg: 235.186
  target:
    north_m: -516.73
    east_m: -925.51
    alt_m: 245.87
  sensors:
  - radar
  - adsb
