format: fisra-scenario/1
name: noncoop-head-on-late
description: 'generated (fisra generate --seed 3, tune-00107): head-on, noncooperative; the manual FIS alone ends in an NMAC'
duration_s: 108.3
aircraft:
- id: uav1
  start:
    north_m: -804.43
    east_m: -748.82
    alt_m: 272.72
    airspeed_mps: 19.344
    heading_deg: 42.949
  target:
    north_m: 1203.1
    east_m: 1119.92
    alt_m: 272.72
  sensors:
  - radar
- id: uav2
  start:
    north_m: 1066.66
    east_m: 983.9
    alt_m: 286.11
    airspeed_mps: 28.738
    heading_deg: 222.974
  target:
    north_m: -1187.61
    east_m: -1116.32
    alt_m: 286.11
  sensors:
  - radar
  avoidance: false
  adsb_out: false
