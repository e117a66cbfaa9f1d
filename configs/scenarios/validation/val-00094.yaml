format: fisra-scenario/1
name: val-00094
description: 'generated: head-on, cooperative, conflict'
duration_s: 104.4
aircraft:
- id: uav1
  start:
    north_m: 1409.06
    east_m: 39.82
    alt_m: 243.68
    airspeed_mps: 29.954
    heading_deg: 181.619
  target:
    north_m: -1497.69
    east_m: -42.32
    alt_m: 243.68
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1166.13
    east_m: 167.59
    alt_m: 219.09
    airspeed_mps: 23.288
    heading_deg: 354.101
  target:
    north_m: 1691.83
    east_m: -127.67
    alt_m: 219.09
  sensors:
  - radar
  - adsb
