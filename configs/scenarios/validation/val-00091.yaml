format: fisra-scenario/1
name: val-00091
description: 'generated: crossing, noncooperative, conflict'
duration_s: 103.5
aircraft:
- id: uav1
  start:
    north_m: 181.04
    east_m: -1195.29
    alt_m: 219.87
    airspeed_mps: 26.024
    heading_deg: 98.613
  target:
    north_m: -181.96
    east_m: 1201.37
    alt_m: 219.87
  sensors:
  - radar
- id: uav2
  start:
    north_m: 991.21
    east_m: 603.38
    alt_m: 222.49
    airspeed_mps: 22.118
    heading_deg: 214.28
  target:
    north_m: -1404.13
    east_m: -1029.38
    alt_m: 222.49
  sensors:
  - radar
  avoidance: false
  adsb_out: false
