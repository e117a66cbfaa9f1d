format: fisra-scenario/1
name: val-00060
description: 'generated: head-on, cooperative, conflict'
duration_s: 85.8
aircraft:
- id: uav1
  start:
    north_m: -255.91
    east_m: 698.74
    alt_m: 266.93
    airspeed_mps: 19.631
    heading_deg: 290.115
  target:
    north_m: 398.02
    east_m: -1086.74
    alt_m: 266.93
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 108.89
    east_m: -884.13
    alt_m: 272.57
    airspeed_mps: 24.802
    heading_deg: 104.523
  target:
    north_m: -417.01
    east_m: 1146.0
    alt_m: 272.57
  sensors:
  - radar
  - adsb
