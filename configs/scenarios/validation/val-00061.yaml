format: fisra-scenario/1
name: val-00061
description: 'generated: crossing, cooperative, conflict'
duration_s: 96.3
aircraft:
- id: uav1
  start:
    north_m: -715.36
    east_m: 610.72
    alt_m: 259.03
    airspeed_mps: 20.659
    heading_deg: 319.512
  target:
    north_m: 1050.06
    east_m: -896.45
    alt_m: 259.03
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 514.55
    east_m: 732.36
    alt_m: 246.65
    airspeed_mps: 19.968
    heading_deg: 236.069
  target:
    north_m: -653.71
    east_m: -1004.14
    alt_m: 246.65
  sensors:
  - radar
  - adsb
