format: fisra-scenario/1
name: val-00062
description: 'generated: crossing, cooperative, conflict'
duration_s: 95.4
aircraft:
- id: uav1
  start:
    north_m: -192.07
    east_m: 1186.91
    alt_m: 214.54
    airspeed_mps: 27.896
    heading_deg: 279.192
  target:
    north_m: 277.53
    east_m: -1715.02
    alt_m: 214.54
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 877.94
    east_m: -85.06
    alt_m: 211.75
    airspeed_mps: 21.408
    heading_deg: 179.777
  target:
    north_m: -1556.62
    east_m: -75.59
    alt_m: 211.75
  sensors:
  - radar
  - adsb
