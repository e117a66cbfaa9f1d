format: fisra-scenario/1
name: val-00062
description: 'generated: overtaking, noncooperative, conflict'
duration_s: 86.2
aircraft:
- id: uav1
  start:
    north_m: -747.3
    east_m: 64.54
    alt_m: 249.46
    airspeed_mps: 18.874
    heading_deg: 355.064
  target:
    north_m: 1782.43
    east_m: -153.93
    alt_m: 249.46
  sensors:
  - radar
- id: uav2
  start:
    north_m: -1091.19
    east_m: 8.13
    alt_m: 251.48
    airspeed_mps: 31.123
    heading_deg: 0.164
  target:
    north_m: 1337.81
    east_m: 15.07
    alt_m: 251.48
  sensors:
  - radar
  avoidance: false
  adsb_out: false
