format: fisra-scenario/1
name: train-00030
description: 'generated: converging, cooperative, conflict'
duration_s: 85.5
aircraft:
- id: uav1
  start:
    north_m: 564.12
    east_m: 802.39
    alt_m: 162.09
    airspeed_mps: 28.592
    heading_deg: 235.066
  target:
    north_m: -688.87
    east_m: -991.43
    alt_m: 162.09
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -822.11
    east_m: 458.53
    alt_m: 179.09
    airspeed_mps: 28.482
    heading_deg: 330.81
  target:
    north_m: 1013.72
    east_m: -567.05
    alt_m: 179.09
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: -275.79
    east_m: -662.17
    alt_m: 163.85
    airspeed_mps: 18.307
    heading_deg: 66.085
  target:
    north_m: 487.61
    east_m: 1059.35
    alt_m: 163.85
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: 691.99
    east_m: -316.71
    alt_m: 160.58
    airspeed_mps: 21.063
    heading_deg: 155.115
  target:
    north_m: -1617.53
    east_m: 754.6
    alt_m: 160.58
  sensors:
  - radar
  - adsb
