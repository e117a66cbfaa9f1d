format: fisra-scenario/1
name: val-00063
description: 'generated: crossing, noncooperative, conflict'
duration_s: 89.7
aircraft:
- id: uav1
  start:
    north_m: -538.8
    east_m: -759.27
    alt_m: 157.02
    airspeed_mps: 24.708
    heading_deg: 54.639
  target:
    north_m: 659.47
    east_m: 929.3
    alt_m: 157.02
  sensors:
  - radar
- id: uav2
  start:
    north_m: -956.91
    east_m: 168.98
    alt_m: 176.11
    airspeed_mps: 24.845
    heading_deg: 350.172
  target:
    north_m: 1538.2
    east_m: -263.26
    alt_m: 176.11
  sensors:
  - radar
  avoidance: false
  adsb_out: false
