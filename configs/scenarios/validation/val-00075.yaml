format: fisra-scenario/1
name: val-00075
description: 'generated: vertical, cooperative, conflict'
duration_s: 99.3
aircraft:
- id: uav1
  start:
    north_m: 550.68
    east_m: 1199.63
    alt_m: 189.87
    airspeed_mps: 28.481
    heading_deg: 245.343
  target:
    north_m: -813.73
    east_m: -1772.68
    alt_m: 189.87
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1089.26
    east_m: -22.74
    alt_m: 252.1
    airspeed_mps: 26.357
    heading_deg: 181.553
  target:
    north_m: -1672.74
    east_m: -97.61
    alt_m: 139.55
  climb_max_mps: 1.258
  sensors:
  - radar
  - adsb
