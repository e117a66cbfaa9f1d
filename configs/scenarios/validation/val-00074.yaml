format: fisra-scenario/1
name: val-00074
description: 'generated: crossing, cooperative, conflict'
duration_s: 106.5
aircraft:
- id: uav1
  start:
    north_m: -1298.36
    east_m: 221.52
    alt_m: 148.36
    airspeed_mps: 26.844
    heading_deg: 350.318
  target:
    north_m: 1412.42
    east_m: -240.99
    alt_m: 148.36
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1042.47
    east_m: 720.63
    alt_m: 151.86
    airspeed_mps: 27.495
    heading_deg: 325.649
  target:
    north_m: 956.53
    east_m: -645.61
    alt_m: 151.86
  sensors:
  - radar
  - adsb
