format: fisra-scenario/1
name: train-00000
description: 'generated: crossing, adsb-only, conflict'
duration_s: 108.7
aircraft:
- id: uav1
  start:
    north_m: -1134.32
    east_m: 727.89
    alt_m: 169.89
    airspeed_mps: 27.042
    heading_deg: 327.312
  target:
    north_m: 1119.13
    east_m: -718.15
    alt_m: 169.89
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -1331.0
    east_m: 217.39
    alt_m: 186.28
    airspeed_mps: 24.458
    heading_deg: 351.17
  target:
    north_m: 1719.73
    east_m: -256.53
    alt_m: 186.28
  sensors:
  - adsb
