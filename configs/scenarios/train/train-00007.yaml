format: fisra-scenario/1
name: train-00007
description: 'generated: crossing, noncooperative, conflict'
duration_s: 103.2
aircraft:
- id: uav1
  start:
    north_m: 842.89
    east_m: 694.94
    alt_m: 178.4
    airspeed_mps: 21.77
    heading_deg: 219.504
  target:
    north_m: -1216.54
    east_m: -1003.0
    alt_m: 178.4
  sensors:
  - radar
- id: uav2
  start:
    north_m: 992.82
    east_m: -394.4
    alt_m: 171.79
    airspeed_mps: 21.757
    heading_deg: 159.772
  target:
    north_m: -1903.13
    east_m: 672.73
    alt_m: 171.79
  sensors:
  - radar
  avoidance: false
  adsb_out: false
