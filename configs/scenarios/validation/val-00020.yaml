format: fisra-scenario/1
name: val-00020
description: 'generated: crossing, noncooperative, conflict'
duration_s: 92.8
aircraft:
- id: uav1
  start:
    north_m: -768.08
    east_m: -843.11
    alt_m: 192.56
    airspeed_mps: 27.318
    heading_deg: 47.666
  target:
    north_m: 1221.71
    east_m: 1341.05
    alt_m: 192.56
  sensors:
  - radar
- id: uav2
  start:
    north_m: 865.47
    east_m: 243.69
    alt_m: 195.2
    airspeed_mps: 19.569
    heading_deg: 201.083
  target:
    north_m: -1739.42
    east_m: -760.57
    alt_m: 195.2
  sensors:
  - radar
  avoidance: false
  adsb_out: false
