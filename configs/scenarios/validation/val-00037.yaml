format: fisra-scenario/1
name: val-00037
description: 'generated: head-on, cooperative, conflict'
duration_s: 94.2
aircraft:
- id: uav1
  start:
    north_m: 957.22
    east_m: 425.62
    alt_m: 142.71
    airspeed_mps: 26.104
    heading_deg: 203.972
  target:
    north_m: -1046.9
    east_m: -465.49
    alt_m: 142.71
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -898.83
    east_m: -452.61
    alt_m: 143.44
    airspeed_mps: 23.293
    heading_deg: 33.186
  target:
    north_m: 1362.85
    east_m: 1026.61
    alt_m: 143.44
  sensors:
  - radar
  - adsb
