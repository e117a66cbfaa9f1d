format: fisra-scenario/1
name: val-00021
description: 'generated: converging, cooperative, conflict'
duration_s: 91.1
aircraft:
- id: uav1
  start:
    north_m: 140.34
    east_m: -865.77
    alt_m: 133.69
    airspeed_mps: 20.68
    heading_deg: 100.489
  target:
    north_m: -347.8
    east_m: 1770.7
    alt_m: 133.69
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 668.29
    east_m: 458.35
    alt_m: 123.71
    airspeed_mps: 19.103
    heading_deg: 213.736
  target:
    north_m: -1460.54
    east_m: -963.33
    alt_m: 123.71
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: -883.36
    east_m: 541.11
    alt_m: 126.27
    airspeed_mps: 27.361
    heading_deg: 327.78
  target:
    north_m: 869.66
    east_m: -563.67
    alt_m: 126.27
  sensors:
  - radar
  - adsb
