format: fisra-scenario/1
name: val-00078
description: 'generated: converging, cooperative, conflict'
duration_s: 107.0
aircraft:
- id: uav1
  start:
    north_m: -573.99
    east_m: 1072.85
    alt_m: 174.0
    airspeed_mps: 24.797
    heading_deg: 298.777
  target:
    north_m: 560.55
    east_m: -992.87
    alt_m: 174.0
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1230.07
    east_m: -265.8
    alt_m: 155.83
    airspeed_mps: 25.981
    heading_deg: 12.328
  target:
    north_m: 1367.03
    east_m: 301.78
    alt_m: 155.83
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: 476.75
    east_m: -1123.76
    alt_m: 155.67
    airspeed_mps: 24.54
    heading_deg: 113.969
  target:
    north_m: -530.76
    east_m: 1142.47
    alt_m: 155.67
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: 1029.99
    east_m: 482.25
    alt_m: 156.64
    airspeed_mps: 20.997
    heading_deg: 205.26
  target:
    north_m: -1034.12
    east_m: -491.69
    alt_m: 156.64
  sensors:
  - radar
  - adsb
