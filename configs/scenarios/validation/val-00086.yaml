format: fisra-scenario/1
name: val-00086
description: 'generated: head-on, cooperative, conflict'
duration_s: 101.3
aircraft:
- id: uav1
  start:
    north_m: 785.31
    east_m: -731.36
    alt_m: 255.3
    airspeed_mps: 21.443
    heading_deg: 137.037
  target:
    north_m: -1437.99
    east_m: 1339.19
    alt_m: 255.3
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -954.68
    east_m: 761.25
    alt_m: 264.63
    airspeed_mps: 28.002
    heading_deg: 325.389
  target:
    north_m: 974.31
    east_m: -570.03
    alt_m: 264.63
  sensors:
  - radar
  - adsb
