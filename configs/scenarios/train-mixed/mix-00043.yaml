format: fisra-scenario/1
name: mix-00043
description: 'generated: vertical, radar vs dark, conflict'
duration_s: 89.6
aircraft:
- id: uav1
  start:
    north_m: -257.24
    east_m: 924.41
    alt_m: 152.98
    airspeed_mps: 23.756
    heading_deg: 285.551
  target:
    north_m: 485.05
    east_m: -1743.03
    alt_m: 152.98
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: 511.97
    east_m: 817.23
    alt_m: 60.0
    airspeed_mps: 27.776
    heading_deg: 238.751
  target:
    north_m: -531.64
    east_m: -902.69
    alt_m: 242.45
  climb_max_mps: 2.237
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
