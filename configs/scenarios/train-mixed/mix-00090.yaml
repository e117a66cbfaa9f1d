format: fisra-scenario/1
name: mix-00090
description: 'generated: head-on, radar vs adsb-out, conflict'
duration_s: 107.9
aircraft:
- id: uav1
  start:
    north_m: -1259.36
    east_m: -491.95
    alt_m: 273.31
    airspeed_mps: 25.522
    heading_deg: 21.337
  target:
    north_m: 1847.48
    east_m: 721.68
    alt_m: 273.31
  sensors:
  - radar
- id: uav2
  start:
    north_m: 1208.65
    east_m: 248.47
    alt_m: 290.69
    airspeed_mps: 22.726
    heading_deg: 195.217
  target:
    north_m: -1849.82
    east_m: -583.49
    alt_m: 290.69
  sensors:
  - radar
  - adsb
  avoidance: false
