format: fisra-scenario/1
name: mix-00071
description: 'generated: crossing, adsb vs dark, conflict'
duration_s: 97.4
aircraft:
- id: uav1
  start:
    north_m: 1065.5
    east_m: 282.22
    alt_m: 181.04
    airspeed_mps: 25.691
    heading_deg: 194.835
  target:
    north_m: -1223.17
    east_m: -323.98
    alt_m: 181.04
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 99.42
    east_m: 1192.65
    alt_m: 201.71
    airspeed_mps: 26.359
    heading_deg: 266.557
  target:
    north_m: -62.97
    east_m: -1506.11
    alt_m: 201.71
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
