format: fisra-scenario/1
name: val-00031
description: 'generated: overtaking, cooperative, conflict'
duration_s: 88.5
aircraft:
- id: uav1
  start:
    north_m: 89.14
    east_m: -759.87
    alt_m: 271.03
    airspeed_mps: 18.383
    heading_deg: 96.691
  target:
    north_m: -153.94
    east_m: 1312.22
    alt_m: 271.03
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 142.19
    east_m: -1120.16
    alt_m: 281.44
    airspeed_mps: 31.357
    heading_deg: 97.502
  target:
    north_m: -173.3
    east_m: 1275.61
    alt_m: 281.44
  sensors:
  - radar
  - adsb
