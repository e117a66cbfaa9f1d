format: fisra-scenario/1
name: val-00097
description: 'generated: crossing, cooperative, conflict'
duration_s: 102.0
aircraft:
- id: uav1
  start:
    north_m: 183.48
    east_m: -1057.39
    alt_m: 205.97
    airspeed_mps: 21.455
    heading_deg: 99.844
  target:
    north_m: -301.68
    east_m: 1738.63
    alt_m: 205.97
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 778.04
    east_m: -641.85
    alt_m: 184.9
    airspeed_mps: 19.498
    heading_deg: 140.803
  target:
    north_m: -931.43
    east_m: 752.2
    alt_m: 184.9
  sensors:
  - radar
  - adsb
