format: fisra-scenario/1
name: val-00079
description: 'generated: crossing, radar vs avoids+adsb-out, conflict'
duration_s: 98.7
aircraft:
- id: uav1
  start:
    north_m: 312.98
    east_m: 1189.4
    alt_m: 212.0
    airspeed_mps: 28.39
    heading_deg: 255.258
  target:
    north_m: -348.14
    east_m: -1323.03
    alt_m: 212.0
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: -1139.44
    east_m: 259.82
    alt_m: 231.05
    airspeed_mps: 26.392
    heading_deg: 349.575
  target:
    north_m: 1010.08
    east_m: -135.65
    alt_m: 231.05
  sensors:
  - radar
  - adsb
