format: fisra-scenario/1
name: val-00006
description: 'generated: converging, adsb vs adsb-out/dark, conflict'
duration_s: 101.8
aircraft:
- id: uav1
  start:
    north_m: 272.15
    east_m: -1012.94
    alt_m: 166.12
    airspeed_mps: 20.936
    heading_deg: 105.82
  target:
    north_m: -460.47
    east_m: 1572.61
    alt_m: 166.12
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 703.49
    east_m: 884.94
    alt_m: 140.41
    airspeed_mps: 23.64
    heading_deg: 231.377
  target:
    north_m: -997.07
    east_m: -1243.58
    alt_m: 140.41
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: -1027.15
    east_m: 42.45
    alt_m: 164.54
    airspeed_mps: 20.895
    heading_deg: 357.482
  target:
    north_m: 1146.66
    east_m: -53.14
    alt_m: 164.54
  sensors:
  - radar
  - adsb
  avoidance: false
