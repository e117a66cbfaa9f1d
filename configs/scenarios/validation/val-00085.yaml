format: fisra-scenario/1
name: val-00085
description: 'generated: converging, adsb-only, conflict'
duration_s: 109.2
aircraft:
- id: uav1
  start:
    north_m: 342.96
    east_m: -1401.04
    alt_m: 183.55
    airspeed_mps: 29.299
    heading_deg: 105.426
  target:
    north_m: -386.74
    east_m: 1243.44
    alt_m: 183.55
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 1257.17
    east_m: 454.36
    alt_m: 198.16
    airspeed_mps: 26.787
    heading_deg: 199.873
  target:
    north_m: -1187.05
    east_m: -429.11
    alt_m: 198.16
  sensors:
  - adsb
- id: uav3
  start:
    north_m: -548.17
    east_m: 1236.28
    alt_m: 198.27
    airspeed_mps: 26.926
    heading_deg: 292.245
  target:
    north_m: 466.49
    east_m: -1244.52
    alt_m: 198.27
  sensors:
  - adsb
- id: uav4
  start:
    north_m: -1201.8
    east_m: -751.71
    alt_m: 193.53
    airspeed_mps: 27.652
    heading_deg: 31.938
  target:
    north_m: 1443.81
    east_m: 897.47
    alt_m: 193.53
  sensors:
  - adsb
