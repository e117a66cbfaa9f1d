format: fisra-scenario/1
name: val-00084
description: 'generated: head-on, cooperative, conflict'
duration_s: 107.6
aircraft:
- id: uav1
  start:
    north_m: -913.94
    east_m: -718.41
    alt_m: 138.23
    airspeed_mps: 22.199
    heading_deg: 38.169
  target:
    north_m: 1052.28
    east_m: 827.16
    alt_m: 138.23
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1058.01
    east_m: 514.93
    alt_m: 156.87
    airspeed_mps: 21.376
    heading_deg: 208.828
  target:
    north_m: -1699.54
    east_m: -1002.8
    alt_m: 156.87
  sensors:
  - radar
  - adsb
