format: fisra-scenario/1
name: val-00045
description: 'generated: crossing, cooperative, conflict'
duration_s: 88.3
aircraft:
- id: uav1
  start:
    north_m: -976.12
    east_m: 301.87
    alt_m: 161.37
    airspeed_mps: 26.416
    heading_deg: 342.815
  target:
    north_m: 1658.56
    east_m: -512.92
    alt_m: 161.37
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 739.84
    east_m: 599.66
    alt_m: 180.23
    airspeed_mps: 26.324
    heading_deg: 224.729
  target:
    north_m: -1104.87
    east_m: -1227.69
    alt_m: 180.23
  sensors:
  - radar
  - adsb
