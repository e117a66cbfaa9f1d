format: fisra-scenario/1
name: train-00010
description: 'generated: head-on, adsb vs adsb-out, symmetric conflict'
duration_s: 96.3
aircraft:
- id: uav1
  start:
    north_m: -590.27
    east_m: -1099.54
    alt_m: 273.17
    airspeed_mps: 28.14
    heading_deg: 61.772
  target:
    north_m: 917.01
    east_m: 1708.17
    alt_m: 273.17
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 590.27
    east_m: 1099.54
    alt_m: 273.17
    airspeed_mps: 28.14
    heading_deg: 241.772
  target:
    north_m: -917.01
    east_m: -1708.17
    alt_m: 273.17
  sensors:
  - radar
  avoidance: false
