format: fisra-scenario/1
name: val-00014
description: 'generated: vertical, radar+adsb vs adsb-out, conflict'
duration_s: 108.8
aircraft:
- id: uav1
  start:
    north_m: 1009.61
    east_m: -575.22
    alt_m: 244.23
    airspeed_mps: 22.117
    heading_deg: 150.328
  target:
    north_m: -917.27
    east_m: 522.61
    alt_m: 244.23
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 132.4
    east_m: 1199.24
    alt_m: 157.64
    airspeed_mps: 22.415
    heading_deg: 264.325
  target:
    north_m: -131.63
    east_m: -1457.64
    alt_m: 303.69
  climb_max_mps: 1.486
  sensors:
  - radar
  avoidance: false
