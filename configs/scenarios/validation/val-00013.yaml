format: fisra-scenario/1
name: val-00013
description: 'generated: vertical, radar+adsb vs dark, conflict'
duration_s: 90.9
aircraft:
- id: uav1
  start:
    north_m: -368.77
    east_m: -877.11
    alt_m: 146.48
    airspeed_mps: 22.7
    heading_deg: 67.197
  target:
    north_m: 743.91
    east_m: 1769.39
    alt_m: 146.48
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -954.15
    east_m: -414.42
    alt_m: 60.0
    airspeed_mps: 26.741
    heading_deg: 23.801
  target:
    north_m: 1365.94
    east_m: 608.9
    alt_m: 226.74
  climb_max_mps: 2.007
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
