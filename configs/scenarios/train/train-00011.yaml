format: fisra-scenario/1
name: train-00011
description: 'generated: crossing, cooperative, conflict'
duration_s: 109.3
aircraft:
- id: uav1
  start:
    north_m: 275.9
    east_m: 1054.74
    alt_m: 165.67
    airspeed_mps: 18.202
    heading_deg: 255.341
  target:
    north_m: -505.88
    east_m: -1933.96
    alt_m: 165.67
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 283.51
    east_m: -1109.57
    alt_m: 162.81
    airspeed_mps: 21.642
    heading_deg: 108.641
  target:
    north_m: -493.16
    east_m: 1192.82
    alt_m: 162.81
  sensors:
  - radar
  - adsb
