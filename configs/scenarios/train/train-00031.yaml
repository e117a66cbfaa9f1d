format: fisra-scenario/1
name: train-00031
description: 'generated: crossing, radar vs dark, conflict'
duration_s: 105.1
aircraft:
- id: uav1
  start:
    north_m: -368.54
    east_m: -1272.37
    alt_m: 165.63
    airspeed_mps: 28.34
    heading_deg: 73.846
  target:
    north_m: 354.26
    east_m: 1223.07
    alt_m: 165.63
  sensors:
  - radar
- id: uav2
  start:
    north_m: 477.91
    east_m: -1079.61
    alt_m: 179.21
    airspeed_mps: 23.192
    heading_deg: 114.337
  target:
    north_m: -551.6
    east_m: 1196.58
    alt_m: 179.21
  sensors:
  - radar
  avoidance: false
  adsb_out: false
