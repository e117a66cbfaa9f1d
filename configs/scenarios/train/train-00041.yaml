format: fisra-scenario/1
name: train-00041
description: 'generated: crossing, radar vs avoids, symmetric conflict'
duration_s: 94.0
aircraft:
- id: uav1
  start:
    north_m: 270.76
    east_m: 1003.92
    alt_m: 241.2
    airspeed_mps: 23.738
    heading_deg: 254.906
  target:
    north_m: -500.2
    east_m: -1854.62
    alt_m: 241.2
  sensors:
  - radar
- id: uav2
  start:
    north_m: 956.62
    east_m: 407.49
    alt_m: 241.2
    airspeed_mps: 23.738
    heading_deg: 203.072
  target:
    north_m: -1767.23
    east_m: -752.79
    alt_m: 241.2
  sensors:
  - radar
  - adsb
  adsb_out: false
