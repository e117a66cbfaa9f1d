format: fisra-scenario/1
name: val-00030
description: 'generated: overtaking, cooperative, conflict'
duration_s: 98.0
aircraft:
- id: uav1
  start:
    north_m: -743.59
    east_m: -619.7
    alt_m: 195.34
    airspeed_mps: 20.488
    heading_deg: 39.807
  target:
    north_m: 1163.99
    east_m: 970.06
    alt_m: 195.34
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -993.62
    east_m: -1067.91
    alt_m: 214.55
    airspeed_mps: 34.0
    heading_deg: 48.232
  target:
    north_m: 942.25
    east_m: 1099.69
    alt_m: 214.55
  sensors:
  - radar
  - adsb
