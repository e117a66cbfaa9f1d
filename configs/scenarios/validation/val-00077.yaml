format: fisra-scenario/1
name: val-00077
description: 'generated: head-on, radar-only, conflict'
duration_s: 105.5
aircraft:
- id: uav1
  start:
    north_m: -896.93
    east_m: 969.06
    alt_m: 251.59
    airspeed_mps: 27.357
    heading_deg: 312.786
  target:
    north_m: 980.68
    east_m: -1059.54
    alt_m: 251.59
  sensors:
  - radar
- id: uav2
  start:
    north_m: 543.05
    east_m: -901.92
    alt_m: 230.43
    airspeed_mps: 18.819
    heading_deg: 125.514
  target:
    north_m: -1076.94
    east_m: 1368.02
    alt_m: 230.43
  sensors:
  - radar
