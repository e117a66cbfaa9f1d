format: fisra-scenario/1
name: val-00086
description: 'generated: crossing, radar+adsb vs adsb-out, conflict'
duration_s: 86.1
aircraft:
- id: uav1
  start:
    north_m: -849.25
    east_m: 556.28
    alt_m: 252.27
    airspeed_mps: 27.612
    heading_deg: 326.774
  target:
    north_m: 1415.25
    east_m: -927.03
    alt_m: 252.27
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -895.83
    east_m: -661.8
    alt_m: 245.32
    airspeed_mps: 29.944
    heading_deg: 37.54
  target:
    north_m: 1293.89
    east_m: 1020.86
    alt_m: 245.32
  sensors:
  - radar
  avoidance: false
