format: fisra-scenario/1
name: val-00001
description: 'generated: crossing, noncooperative, conflict'
duration_s: 102.1
aircraft:
- id: uav1
  start:
    north_m: -1317.12
    east_m: -91.73
    alt_m: 182.66
    airspeed_mps: 27.307
    heading_deg: 3.984
  target:
    north_m: 1919.57
    east_m: 133.68
    alt_m: 182.66
  sensors:
  - radar
- id: uav2
  start:
    north_m: 837.55
    east_m: 655.91
    alt_m: 174.96
    airspeed_mps: 21.818
    heading_deg: 219.214
  target:
    north_m: -1131.62
    east_m: -950.94
    alt_m: 174.96
  sensors:
  - radar
  avoidance: false
  adsb_out: false
