format: fisra-scenario/1
name: train-00032
description: 'generated: overtaking, adsb vs avoids+adsb-out, symmetric conflict'
duration_s: 87.7
aircraft:
- id: uav1
  start:
    north_m: 733.55
    east_m: 354.51
    alt_m: 206.95
    airspeed_mps: 20.38
    heading_deg: 205.793
  target:
    north_m: -1577.64
    east_m: -762.44
    alt_m: 206.95
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 1187.31
    east_m: 404.58
    alt_m: 206.95
    airspeed_mps: 34.0
    heading_deg: 198.817
  target:
    north_m: -1658.57
    east_m: -565.16
    alt_m: 206.95
  sensors:
  - radar
  - adsb
