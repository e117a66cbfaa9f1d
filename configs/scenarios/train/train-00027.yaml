format: fisra-scenario/1
name: train-00027
description: 'generated: crossing, cooperative, symmetric conflict'
duration_s: 102.9
aircraft:
- id: uav1
  start:
    north_m: -211.39
    east_m: -1243.81
    alt_m: 274.28
    airspeed_mps: 27.663
    heading_deg: 80.354
  target:
    north_m: 213.0
    east_m: 1253.24
    alt_m: 274.28
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1249.09
    east_m: 177.56
    alt_m: 274.28
    airspeed_mps: 27.663
    heading_deg: 188.091
  target:
    north_m: -1258.56
    east_m: -178.91
    alt_m: 274.28
  sensors:
  - radar
  - adsb
