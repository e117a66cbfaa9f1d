format: fisra-scenario/1
name: val-00093
description: 'generated: crossing, cooperative, conflict'
duration_s: 90.3
aircraft:
- id: uav1
  start:
    north_m: 901.72
    east_m: -435.95
    alt_m: 213.42
    airspeed_mps: 26.269
    heading_deg: 154.198
  target:
    north_m: -1136.99
    east_m: 549.7
    alt_m: 213.42
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 348.29
    east_m: -778.66
    alt_m: 217.32
    airspeed_mps: 21.679
    heading_deg: 115.209
  target:
    north_m: -810.35
    east_m: 1682.53
    alt_m: 217.32
  sensors:
  - radar
  - adsb
