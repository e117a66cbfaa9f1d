format: fisra-scenario/1
name: val-00009
description: 'generated: vertical, cooperative, conflict'
duration_s: 92.2
aircraft:
- id: uav1
  start:
    north_m: -437.44
    east_m: -806.52
    alt_m: 136.88
    airspeed_mps: 21.094
    heading_deg: 61.526
  target:
    north_m: 938.17
    east_m: 1729.74
    alt_m: 136.88
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -715.94
    east_m: 708.09
    alt_m: 92.7
    airspeed_mps: 23.587
    heading_deg: 315.333
  target:
    north_m: 1382.9
    east_m: -1366.47
    alt_m: 186.29
  climb_max_mps: 1.235
  sensors:
  - radar
  - adsb
