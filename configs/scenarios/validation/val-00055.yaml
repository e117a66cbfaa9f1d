format: fisra-scenario/1
name: val-00055
description: 'generated: overtaking, cooperative, conflict'
duration_s: 88.1
aircraft:
- id: uav1
  start:
    north_m: -685.47
    east_m: 408.5
    alt_m: 266.62
    airspeed_mps: 19.91
    heading_deg: 329.208
  target:
    north_m: 1272.14
    east_m: -758.12
    alt_m: 266.62
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -996.78
    east_m: 795.03
    alt_m: 251.16
    airspeed_mps: 34.0
    heading_deg: 324.839
  target:
    north_m: 1679.18
    east_m: -1089.93
    alt_m: 251.16
  sensors:
  - radar
  - adsb
