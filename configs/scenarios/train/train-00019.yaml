format: fisra-scenario/1
name: train-00019
description: 'generated: crossing, noncooperative, symmetric conflict'
duration_s: 92.1
aircraft:
- id: uav1
  start:
    north_m: 371.98
    east_m: -1006.38
    alt_m: 251.92
    airspeed_mps: 27.975
    heading_deg: 110.286
  target:
    north_m: -408.35
    east_m: 1104.77
    alt_m: 251.92
  sensors:
  - radar
- id: uav2
  start:
    north_m: 844.81
    east_m: 661.42
    alt_m: 251.92
    airspeed_mps: 27.975
    heading_deg: 218.058
  target:
    north_m: -927.4
    east_m: -726.09
    alt_m: 251.92
  sensors:
  - radar
  avoidance: false
  adsb_out: false
