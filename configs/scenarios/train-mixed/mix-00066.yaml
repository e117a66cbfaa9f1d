format: fisra-scenario/1
name: mix-00066
description: 'generated: crossing, radar vs adsb-out, conflict'
duration_s: 95.4
aircraft:
- id: uav1
  start:
    north_m: -31.85
    east_m: 930.95
    alt_m: 255.46
    airspeed_mps: 21.098
    heading_deg: 271.959
  target:
    north_m: 41.88
    east_m: -1224.42
    alt_m: 255.46
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: 878.81
    east_m: 390.39
    alt_m: 232.8
    airspeed_mps: 22.854
    heading_deg: 206.756
  target:
    north_m: -1811.26
    east_m: -965.85
    alt_m: 232.8
  sensors:
  - radar
  avoidance: false
