format: fisra-scenario/1
name: val-00059
description: 'generated: vertical, cooperative, conflict'
duration_s: 108.1
aircraft:
- id: uav1
  start:
    north_m: -1171.64
    east_m: -383.81
    alt_m: 212.55
    airspeed_mps: 22.947
    heading_deg: 18.138
  target:
    north_m: 1756.89
    east_m: 575.52
    alt_m: 212.55
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 742.62
    east_m: -1071.35
    alt_m: 304.59
    airspeed_mps: 24.05
    heading_deg: 125.872
  target:
    north_m: -1134.59
    east_m: 1524.55
    alt_m: 160.37
  climb_max_mps: 1.304
  sensors:
  - radar
  - adsb
