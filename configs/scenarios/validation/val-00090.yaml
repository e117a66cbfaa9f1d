format: fisra-scenario/1
name: val-00090
description: 'generated: crossing, cooperative, conflict'
duration_s: 87.0
aircraft:
- id: uav1
  start:
    north_m: 343.4
    east_m: -651.41
    alt_m: 131.65
    airspeed_mps: 18.069
    heading_deg: 117.796
  target:
    north_m: -596.85
    east_m: 1132.21
    alt_m: 131.65
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -799.09
    east_m: -379.66
    alt_m: 150.64
    airspeed_mps: 25.289
    heading_deg: 26.637
  target:
    north_m: 1020.13
    east_m: 532.79
    alt_m: 150.64
  sensors:
  - radar
  - adsb
