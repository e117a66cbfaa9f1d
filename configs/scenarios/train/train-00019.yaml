format: fisra-scenario/1
name: train-00019
description: 'generated: converging, cooperative, conflict'
duration_s: 86.5
aircraft:
- id: uav1
  start:
    north_m: 715.36
    east_m: 419.89
    alt_m: 215.42
    airspeed_mps: 21.398
    heading_deg: 210.529
  target:
    north_m: -1570.73
    east_m: -928.29
    alt_m: 215.42
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -881.16
    east_m: 423.23
    alt_m: 231.59
    airspeed_mps: 27.975
    heading_deg: 334.416
  target:
    north_m: 1061.34
    east_m: -506.8
    alt_m: 231.59
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: 25.44
    east_m: -888.94
    alt_m: 214.71
    airspeed_mps: 23.928
    heading_deg: 91.689
  target:
    north_m: -45.67
    east_m: 1523.04
    alt_m: 214.71
  sensors:
  - radar
  - adsb
