format: fisra-scenario/1
name: mix-ap-00030
description: 'generated: head-on, radar vs adsb-out, conflict'
duration_s: 86.8
aircraft:
- id: uav1
  start:
    north_m: -1020.54
    east_m: -42.33
    alt_m: 222.02
    airspeed_mps: 28.18
    heading_deg: 2.375
  target:
    north_m: 1450.89
    east_m: 60.19
    alt_m: 222.02
  sensors:
  - radar
  adsb_out: false
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 880.25
    east_m: 63.86
    alt_m: 239.98
    airspeed_mps: 23.877
    heading_deg: 190.634
  target:
    north_m: -1377.39
    east_m: -360.03
    alt_m: 239.98
  sensors:
  - radar
  avoidance: false
