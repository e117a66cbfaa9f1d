format: fisra-scenario/1
name: val-00019
description: 'generated: converging, cooperative, conflict'
duration_s: 96.1
aircraft:
- id: uav1
  start:
    north_m: 948.21
    east_m: 354.62
    alt_m: 221.69
    airspeed_mps: 23.55
    heading_deg: 201.031
  target:
    north_m: -1150.36
    east_m: -452.24
    alt_m: 221.69
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -829.15
    east_m: 762.65
    alt_m: 242.93
    airspeed_mps: 26.24
    heading_deg: 317.695
  target:
    north_m: 1013.49
    east_m: -914.31
    alt_m: 242.93
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: -153.93
    east_m: -1272.97
    alt_m: 236.63
    airspeed_mps: 28.992
    heading_deg: 82.878
  target:
    north_m: 242.02
    east_m: 1896.06
    alt_m: 236.63
  sensors:
  - radar
  - adsb
