format: fisra-scenario/1
name: val-00070
description: 'generated: head-on, adsb-only, conflict'
duration_s: 95.0
aircraft:
- id: uav1
  start:
    north_m: 576.25
    east_m: -656.38
    alt_m: 143.58
    airspeed_mps: 18.23
    heading_deg: 131.281
  target:
    north_m: -1311.0
    east_m: 1493.29
    alt_m: 143.58
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -805.93
    east_m: 983.11
    alt_m: 131.31
    airspeed_mps: 29.239
    heading_deg: 311.468
  target:
    north_m: 1354.82
    east_m: -1461.92
    alt_m: 131.31
  sensors:
  - adsb
