format: fisra-scenario/1
name: val-00068
description: 'generated: crossing, noncooperative, conflict'
duration_s: 88.5
aircraft:
- id: uav1
  start:
    north_m: -566.81
    east_m: 833.98
    alt_m: 128.95
    airspeed_mps: 25.671
    heading_deg: 304.202
  target:
    north_m: 1030.81
    east_m: -1516.69
    alt_m: 128.95
  sensors:
  - radar
- id: uav2
  start:
    north_m: 1119.63
    east_m: -205.15
    alt_m: 140.43
    airspeed_mps: 29.801
    heading_deg: 171.771
  target:
    north_m: -1942.96
    east_m: 237.75
    alt_m: 140.43
  sensors:
  - radar
  avoidance: false
  adsb_out: false
