format: fisra-scenario/1
name: val-00040
description: 'generated: overtaking, adsb-only, conflict'
duration_s: 108.3
aircraft:
- id: uav1
  start:
    north_m: 1082.02
    east_m: 312.49
    alt_m: 205.51
    airspeed_mps: 20.693
    heading_deg: 196.109
  target:
    north_m: -1253.18
    east_m: -361.92
    alt_m: 205.51
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 1611.2
    east_m: 575.04
    alt_m: 185.59
    airspeed_mps: 34.0
    heading_deg: 201.686
  target:
    north_m: -1302.21
    east_m: -583.51
    alt_m: 185.59
  sensors:
  - adsb
