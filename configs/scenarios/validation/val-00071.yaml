format: fisra-scenario/1
name: val-00071
description: 'generated: crossing, cooperative, conflict'
duration_s: 87.8
aircraft:
- id: uav1
  start:
    north_m: 1018.27
    east_m: 170.09
    alt_m: 188.56
    airspeed_mps: 29.093
    heading_deg: 189.483
  target:
    north_m: -1169.05
    east_m: -195.28
    alt_m: 188.56
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 779.38
    east_m: 485.79
    alt_m: 206.61
    airspeed_mps: 23.459
    heading_deg: 212.197
  target:
    north_m: -1076.59
    east_m: -682.84
    alt_m: 206.61
  sensors:
  - radar
  - adsb
