format: fisra-scenario/1
name: val-00041
description: 'generated: crossing, noncooperative, conflict'
duration_s: 86.4
aircraft:
- id: uav1
  start:
    north_m: -218.95
    east_m: -739.74
    alt_m: 273.95
    airspeed_mps: 19.483
    heading_deg: 73.512
  target:
    north_m: 526.7
    east_m: 1779.51
    alt_m: 273.95
  sensors:
  - radar
- id: uav2
  start:
    north_m: -56.76
    east_m: 817.79
    alt_m: 261.04
    airspeed_mps: 22.829
    heading_deg: 275.498
  target:
    north_m: 126.11
    east_m: -1082.06
    alt_m: 261.04
  sensors:
  - radar
  avoidance: false
  adsb_out: false
