format: fisra-scenario/1
name: val-00045
description: 'generated: vertical, adsb-only, conflict'
duration_s: 95.1
aircraft:
- id: uav1
  start:
    north_m: -672.14
    east_m: -583.02
    alt_m: 256.93
    airspeed_mps: 19.232
    heading_deg: 40.938
  target:
    north_m: 1168.66
    east_m: 1013.7
    alt_m: 256.93
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 939.14
    east_m: -361.19
    alt_m: 124.18
    airspeed_mps: 22.996
    heading_deg: 159.462
  target:
    north_m: -1436.14
    east_m: 528.68
    alt_m: 344.3
  climb_max_mps: 2.184
  sensors:
  - adsb
