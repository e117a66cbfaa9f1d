format: fisra-scenario/1
name: train-00040
description: 'generated: head-on, radar vs avoids+adsb-out, conflict'
duration_s: 96.4
aircraft:
- id: uav1
  start:
    north_m: 976.05
    east_m: -287.0
    alt_m: 216.16
    airspeed_mps: 22.379
    heading_deg: 163.615
  target:
    north_m: -1702.78
    east_m: 500.68
    alt_m: 216.16
  sensors:
  - radar
- id: uav2
  start:
    north_m: -1053.75
    east_m: 261.76
    alt_m: 205.42
    airspeed_mps: 24.203
    heading_deg: 346.672
  target:
    north_m: 1742.35
    east_m: -400.66
    alt_m: 205.42
  sensors:
  - radar
  - adsb
