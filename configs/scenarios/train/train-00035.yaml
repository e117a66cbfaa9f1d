format: fisra-scenario/1
name: train-00035
description: 'generated: crossing, cooperative, conflict'
duration_s: 93.4
aircraft:
- id: uav1
  start:
    north_m: -637.14
    east_m: 567.12
    alt_m: 230.3
    airspeed_mps: 18.421
    heading_deg: 318.328
  target:
    north_m: 1456.84
    east_m: -1296.72
    alt_m: 230.3
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1083.77
    east_m: -207.66
    alt_m: 222.86
    airspeed_mps: 27.243
    heading_deg: 11.455
  target:
    north_m: 1176.52
    east_m: 250.37
    alt_m: 222.86
  sensors:
  - radar
  - adsb
