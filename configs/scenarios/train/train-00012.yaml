format: fisra-scenario/1
name: train-00012
description: 'generated: crossing, noncooperative, conflict'
duration_s: 89.7
aircraft:
- id: uav1
  start:
    north_m: 773.9
    east_m: -240.59
    alt_m: 227.95
    airspeed_mps: 19.728
    heading_deg: 162.731
  target:
    north_m: -1218.78
    east_m: 378.89
    alt_m: 227.95
  sensors:
  - radar
- id: uav2
  start:
    north_m: 328.79
    east_m: 980.09
    alt_m: 210.88
    airspeed_mps: 26.608
    heading_deg: 254.173
  target:
    north_m: -249.12
    east_m: -1058.52
    alt_m: 210.88
  sensors:
  - radar
  avoidance: false
  adsb_out: false
