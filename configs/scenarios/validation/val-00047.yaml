format: fisra-scenario/1
name: val-00047
description: 'generated: crossing, cooperative, conflict'
duration_s: 90.9
aircraft:
- id: uav1
  start:
    north_m: -722.36
    east_m: 426.96
    alt_m: 205.96
    airspeed_mps: 20.484
    heading_deg: 329.414
  target:
    north_m: 927.55
    east_m: -548.24
    alt_m: 205.96
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -697.14
    east_m: -902.44
    alt_m: 212.74
    airspeed_mps: 27.438
    heading_deg: 53.305
  target:
    north_m: 1134.94
    east_m: 1555.94
    alt_m: 212.74
  sensors:
  - radar
  - adsb
