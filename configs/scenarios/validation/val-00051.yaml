format: fisra-scenario/1
name: val-00051
description: 'generated: converging, cooperative, conflict'
duration_s: 88.0
aircraft:
- id: uav1
  start:
    north_m: 469.15
    east_m: -797.04
    alt_m: 153.49
    airspeed_mps: 23.426
    heading_deg: 121.252
  target:
    north_m: -985.66
    east_m: 1600.25
    alt_m: 153.49
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 823.78
    east_m: 456.3
    alt_m: 164.05
    airspeed_mps: 23.603
    heading_deg: 209.11
  target:
    north_m: -1263.72
    east_m: -706.09
    alt_m: 164.05
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: -473.49
    east_m: 987.37
    alt_m: 164.95
    airspeed_mps: 28.3
    heading_deg: 294.111
  target:
    north_m: 772.12
    east_m: -1795.75
    alt_m: 164.95
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: -634.23
    east_m: -441.42
    alt_m: 149.63
    airspeed_mps: 18.021
    heading_deg: 35.127
  target:
    north_m: 935.89
    east_m: 663.2
    alt_m: 149.63
  sensors:
  - radar
  - adsb
