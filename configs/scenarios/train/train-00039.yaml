format: fisra-scenario/1
name: train-00039
description: 'generated: converging, cooperative, symmetric conflict'
duration_s: 95.9
aircraft:
- id: uav1
  start:
    north_m: -223.38
    east_m: -911.16
    alt_m: 249.12
    airspeed_mps: 20.411
    heading_deg: 76.225
  target:
    north_m: 388.53
    east_m: 1584.82
    alt_m: 249.12
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 900.78
    east_m: 262.13
    alt_m: 249.12
    airspeed_mps: 20.411
    heading_deg: 196.225
  target:
    north_m: -1566.76
    east_m: -455.94
    alt_m: 249.12
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: -677.4
    east_m: 649.03
    alt_m: 249.12
    airspeed_mps: 20.411
    heading_deg: 316.225
  target:
    north_m: 1178.23
    east_m: -1128.88
    alt_m: 249.12
  sensors:
  - radar
  - adsb
