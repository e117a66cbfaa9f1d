format: fisra-scenario/1
name: train-00022
description: 'generated: overtaking, cooperative, symmetric conflict'
duration_s: 93.8
aircraft:
- id: uav1
  start:
    north_m: 937.51
    east_m: -204.44
    alt_m: 206.93
    airspeed_mps: 21.78
    heading_deg: 167.698
  target:
    north_m: -1790.95
    east_m: 390.55
    alt_m: 206.93
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1349.19
    east_m: -363.5
    alt_m: 206.93
    airspeed_mps: 34.0
    heading_deg: 164.921
  target:
    north_m: -1769.92
    east_m: 476.85
    alt_m: 206.93
  sensors:
  - radar
  - adsb
