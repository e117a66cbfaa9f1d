format: fisra-scenario/1
name: val-00084
description: 'generated: converging, radar-only, conflict'
duration_s: 86.4
aircraft:
- id: uav1
  start:
    north_m: 502.95
    east_m: -679.43
    alt_m: 226.87
    airspeed_mps: 23.779
    heading_deg: 128.323
  target:
    north_m: -702.25
    east_m: 845.37
    alt_m: 226.87
  sensors:
  - radar
- id: uav2
  start:
    north_m: 825.37
    east_m: 356.77
    alt_m: 239.26
    airspeed_mps: 22.722
    heading_deg: 203.134
  target:
    north_m: -1692.7
    east_m: -719.03
    alt_m: 239.26
  sensors:
  - radar
- id: uav3
  start:
    north_m: -527.82
    east_m: 653.91
    alt_m: 241.53
    airspeed_mps: 23.272
    heading_deg: 305.561
  target:
    north_m: 601.13
    east_m: -925.28
    alt_m: 241.53
  sensors:
  - radar
- id: uav4
  start:
    north_m: -669.05
    east_m: -411.91
    alt_m: 221.15
    airspeed_mps: 19.796
    heading_deg: 31.619
  target:
    north_m: 1686.52
    east_m: 1038.3
    alt_m: 221.15
  sensors:
  - radar
