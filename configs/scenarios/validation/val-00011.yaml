format: fisra-scenario/1
name: val-00011
description: 'generated: overtaking, adsb-only, conflict'
duration_s: 103.5
aircraft:
- id: uav1
  start:
    north_m: -920.73
    east_m: 487.2
    alt_m: 275.63
    airspeed_mps: 20.604
    heading_deg: 332.115
  target:
    north_m: 1019.57
    east_m: -539.5
    alt_m: 275.63
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -1287.65
    east_m: 833.59
    alt_m: 263.61
    airspeed_mps: 34.0
    heading_deg: 328.129
  target:
    north_m: 1317.24
    east_m: -785.96
    alt_m: 263.61
  sensors:
  - adsb
