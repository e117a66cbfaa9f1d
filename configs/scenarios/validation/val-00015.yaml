format: fisra-scenario/1
name: val-00015
description: 'generated: head-on, cooperative, conflict'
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
  - radar
  - adsb
- id: uav2
  start:
    north_m: -109.88
    east_m: -990.34
    alt_m: 302.63
    airspeed_mps: 20.777
    heading_deg: 90.331
  target:
    north_m: -122.37
    east_m: 1169.98
    alt_m: 302.63
  sensors:
  - radar
  - adsb
