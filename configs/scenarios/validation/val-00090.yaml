format: fisra-scenario/1
name: val-00090
description: 'generated: vertical, cooperative, conflict'
duration_s: 104.5
aircraft:
- id: uav1
  start:
    north_m: -560.35
    east_m: -1332.63
    alt_m: 224.42
    airspeed_mps: 29.145
    heading_deg: 67.194
  target:
    north_m: 761.66
    east_m: 1811.38
    alt_m: 224.42
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1058.07
    east_m: 373.59
    alt_m: 62.53
    airspeed_mps: 21.443
    heading_deg: 204.231
  target:
    north_m: -946.68
    east_m: -528.7
    alt_m: 331.1
  climb_max_mps: 2.667
  sensors:
  - radar
  - adsb
