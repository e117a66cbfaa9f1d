format: fisra-scenario/1
name: mix-00047
description: 'generated: overtaking, adsb vs dark, conflict'
duration_s: 98.6
aircraft:
- id: uav1
  start:
    north_m: 286.77
    east_m: -902.02
    alt_m: 240.22
    airspeed_mps: 20.047
    heading_deg: 107.637
  target:
    north_m: -307.95
    east_m: 968.63
    alt_m: 240.22
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 641.52
    east_m: -1271.93
    alt_m: 258.55
    airspeed_mps: 31.469
    heading_deg: 117.314
  target:
    north_m: -881.48
    east_m: 1677.04
    alt_m: 258.55
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
