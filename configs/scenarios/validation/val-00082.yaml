format: fisra-scenario/1
name: val-00082
description: 'generated: head-on, adsb-only, conflict'
duration_s: 107.6
aircraft:
- id: uav1
  start:
    north_m: 1263.48
    east_m: 733.02
    alt_m: 198.67
    airspeed_mps: 28.53
    heading_deg: 210.121
  target:
    north_m: -1589.13
    east_m: -921.94
    alt_m: 198.67
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -980.66
    east_m: -680.15
    alt_m: 184.08
    airspeed_mps: 23.44
    heading_deg: 35.087
  target:
    north_m: 991.43
    east_m: 705.17
    alt_m: 184.08
  sensors:
  - adsb
