format: fisra-scenario/1
name: train-00004
description: 'generated: converging, cooperative, conflict'
duration_s: 107.4
aircraft:
- id: uav1
  start:
    north_m: -415.54
    east_m: -1058.91
    alt_m: 192.45
    airspeed_mps: 20.947
    heading_deg: 69.936
  target:
    north_m: 582.55
    east_m: 1673.8
    alt_m: 192.45
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1307.77
    east_m: -85.84
    alt_m: 174.52
    airspeed_mps: 27.906
    heading_deg: 175.838
  target:
    north_m: -1182.21
    east_m: 95.36
    alt_m: 174.52
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: -531.5
    east_m: 950.47
    alt_m: 193.37
    airspeed_mps: 20.143
    heading_deg: 299.584
  target:
    north_m: 700.83
    east_m: -1220.23
    alt_m: 193.37
  sensors:
  - radar
  - adsb
