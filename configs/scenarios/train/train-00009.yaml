format: fisra-scenario/1
name: train-00009
description: 'generated: vertical, cooperative, conflict'
duration_s: 109.1
aircraft:
- id: uav1
  start:
    north_m: 801.82
    east_m: 796.4
    alt_m: 184.26
    airspeed_mps: 20.254
    heading_deg: 224.806
  target:
    north_m: -986.26
    east_m: -979.59
    alt_m: 184.26
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -781.8
    east_m: 1006.74
    alt_m: 16.19
    airspeed_mps: 22.71
    heading_deg: 308.898
  target:
    north_m: 1241.93
    east_m: -1501.45
    alt_m: 291.56
  climb_max_mps: 2.682
  sensors:
  - radar
  - adsb
