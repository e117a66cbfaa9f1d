format: fisra-scenario/1
name: val-00039
description: 'generated: converging, radar-only, conflict'
duration_s: 99.7
aircraft:
- id: uav1
  start:
    north_m: -495.24
    east_m: -1052.08
    alt_m: 157.2
    airspeed_mps: 26.032
    heading_deg: 64.53
  target:
    north_m: 583.51
    east_m: 1212.64
    alt_m: 157.2
  sensors:
  - radar
- id: uav2
  start:
    north_m: 990.74
    east_m: -28.66
    alt_m: 151.76
    airspeed_mps: 20.243
    heading_deg: 178.521
  target:
    north_m: -1442.92
    east_m: 34.19
    alt_m: 151.76
  sensors:
  - radar
- id: uav3
  start:
    north_m: -585.12
    east_m: 781.15
    alt_m: 151.99
    airspeed_mps: 19.343
    heading_deg: 306.75
  target:
    north_m: 1086.66
    east_m: -1457.6
    alt_m: 151.99
  sensors:
  - radar
