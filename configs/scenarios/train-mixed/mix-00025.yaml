format: fisra-scenario/1
name: mix-00025
description: 'generated: head-on, radar+adsb vs avoids, conflict'
duration_s: 86.9
aircraft:
- id: uav1
  start:
    north_m: -717.56
    east_m: -661.07
    alt_m: 262.58
    airspeed_mps: 27.909
    heading_deg: 42.653
  target:
    north_m: 839.32
    east_m: 773.24
    alt_m: 262.58
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 706.62
    east_m: 682.64
    alt_m: 246.38
    airspeed_mps: 25.768
    heading_deg: 228.432
  target:
    north_m: -1172.85
    east_m: -1436.66
    alt_m: 246.38
  sensors:
  - radar
  adsb_out: false
