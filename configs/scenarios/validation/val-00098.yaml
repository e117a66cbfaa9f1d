format: fisra-scenario/1
name: val-00098
description: 'generated: crossing, noncooperative, conflict'
duration_s: 106.6
aircraft:
- id: uav1
  start:
    north_m: -610.59
    east_m: 1057.27
    alt_m: 217.82
    airspeed_mps: 24.262
    heading_deg: 300.007
  target:
    north_m: 702.32
    east_m: -1216.11
    alt_m: 217.82
  sensors:
  - radar
- id: uav2
  start:
    north_m: -1088.59
    east_m: -565.92
    alt_m: 204.12
    airspeed_mps: 24.633
    heading_deg: 28.058
  target:
    north_m: 1038.7
    east_m: 567.96
    alt_m: 204.12
  sensors:
  - radar
  avoidance: false
  adsb_out: false
