format: fisra-scenario/1
name: val-00060
description: 'generated: head-on, radar-only, conflict'
duration_s: 106.5
aircraft:
- id: uav1
  start:
    north_m: -982.22
    east_m: 1004.27
    alt_m: 247.92
    airspeed_mps: 27.34
    heading_deg: 314.364
  target:
    north_m: 1373.95
    east_m: -1404.79
    alt_m: 247.92
  sensors:
  - radar
- id: uav2
  start:
    north_m: 1008.77
    east_m: -840.24
    alt_m: 272.46
    airspeed_mps: 25.281
    heading_deg: 141.333
  target:
    north_m: -1545.68
    east_m: 1203.82
    alt_m: 272.46
  sensors:
  - radar
