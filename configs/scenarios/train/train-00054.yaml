format: fisra-scenario/1
name: train-00054
description: 'generated: converging, radar vs adsb-out/dark, conflict'
duration_s: 106.4
aircraft:
- id: uav1
  start:
    north_m: 923.53
    east_m: 851.37
    alt_m: 126.64
    airspeed_mps: 24.254
    heading_deg: 223.693
  target:
    north_m: -1273.72
    east_m: -1247.87
    alt_m: 126.64
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: -1330.28
    east_m: 12.25
    alt_m: 131.44
    airspeed_mps: 26.429
    heading_deg: 358.828
  target:
    north_m: 1888.96
    east_m: -53.6
    alt_m: 131.44
  sensors:
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: 325.12
    east_m: -1177.02
    alt_m: 119.39
    airspeed_mps: 24.684
    heading_deg: 105.497
  target:
    north_m: -352.43
    east_m: 1266.7
    alt_m: 119.39
  sensors:
  - radar
  avoidance: false
  adsb_out: false
