format: fisra-scenario/1
name: val-00034
description: 'generated: vertical, cooperative, conflict'
duration_s: 102.1
aircraft:
- id: uav1
  start:
    north_m: -880.37
    east_m: -568.98
    alt_m: 263.36
    airspeed_mps: 20.652
    heading_deg: 32.874
  target:
    north_m: 1496.69
    east_m: 967.31
    alt_m: 263.36
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -962.7
    east_m: 715.99
    alt_m: 427.57
    airspeed_mps: 27.592
    heading_deg: 325.82
  target:
    north_m: 1322.5
    east_m: -835.88
    alt_m: 172.58
  climb_max_mps: 2.269
  sensors:
  - radar
  - adsb
