format: fisra-scenario/1
name: val-00050
description: 'generated: head-on, cooperative, conflict'
duration_s: 100.9
aircraft:
- id: uav1
  start:
    north_m: 314.35
    east_m: -1345.86
    alt_m: 186.41
    airspeed_mps: 29.333
    heading_deg: 103.147
  target:
    north_m: -442.21
    east_m: 1893.29
    alt_m: 186.41
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -46.22
    east_m: 1174.65
    alt_m: 171.75
    airspeed_mps: 25.072
    heading_deg: 274.915
  target:
    north_m: 186.79
    east_m: -1534.67
    alt_m: 171.75
  sensors:
  - radar
  - adsb
