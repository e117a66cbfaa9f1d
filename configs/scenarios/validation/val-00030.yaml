format: fisra-scenario/1
name: val-00030
description: 'generated: head-on, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 85.3
aircraft:
- id: uav1
  start:
    north_m: -593.93
    east_m: -731.07
    alt_m: 134.99
    airspeed_mps: 27.234
    heading_deg: 50.909
  target:
    north_m: 776.15
    east_m: 955.36
    alt_m: 134.99
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 635.07
    east_m: 577.41
    alt_m: 115.43
    airspeed_mps: 24.11
    heading_deg: 229.326
  target:
    north_m: -708.55
    east_m: -986.11
    alt_m: 115.43
  sensors:
  - radar
  - adsb
