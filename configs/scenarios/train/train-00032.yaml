format: fisra-scenario/1
name: train-00032
description: 'generated: converging, adsb-only, conflict'
duration_s: 103.0
aircraft:
- id: uav1
  start:
    north_m: 361.03
    east_m: 990.21
    alt_m: 219.63
    airspeed_mps: 20.127
    heading_deg: 252.041
  target:
    north_m: -523.76
    east_m: -1739.48
    alt_m: 219.63
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -977.74
    east_m: -300.24
    alt_m: 207.67
    airspeed_mps: 20.57
    heading_deg: 16.762
  target:
    north_m: 1138.35
    east_m: 337.1
    alt_m: 207.67
  sensors:
  - adsb
- id: uav3
  start:
    north_m: 632.93
    east_m: -754.21
    alt_m: 199.05
    airspeed_mps: 19.079
    heading_deg: 131.504
  target:
    north_m: -1255.17
    east_m: 1379.58
    alt_m: 199.05
  sensors:
  - adsb
