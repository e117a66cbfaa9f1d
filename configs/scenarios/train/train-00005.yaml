format: fisra-scenario/1
name: train-00005
description: 'generated: vertical, cooperative, symmetric conflict'
duration_s: 105.8
aircraft:
- id: uav1
  start:
    north_m: -808.03
    east_m: 806.54
    alt_m: 130.03
    airspeed_mps: 21.801
    heading_deg: 315.053
  target:
    north_m: 1197.06
    east_m: -1194.85
    alt_m: 130.03
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1077.26
    east_m: 378.07
    alt_m: 63.49
    airspeed_mps: 21.801
    heading_deg: 199.339
  target:
    north_m: -1595.91
    east_m: -560.09
    alt_m: 170.5
  climb_max_mps: 1.012
  sensors:
  - radar
  - adsb
