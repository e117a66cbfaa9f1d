format: fisra-scenario/1
name: val-00009
description: 'generated: crossing, adsb vs avoids+adsb-out, conflict'
duration_s: 99.9
aircraft:
- id: uav1
  start:
    north_m: 29.26
    east_m: 1050.77
    alt_m: 278.24
    airspeed_mps: 23.23
    heading_deg: 268.405
  target:
    north_m: -29.65
    east_m: -1064.96
    alt_m: 278.24
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 862.89
    east_m: -332.72
    alt_m: 302.63
    airspeed_mps: 20.777
    heading_deg: 164.561
  target:
    north_m: -1219.52
    east_m: 242.38
    alt_m: 302.63
  sensors:
  - radar
  - adsb
