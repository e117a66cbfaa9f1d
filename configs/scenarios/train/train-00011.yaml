format: fisra-scenario/1
name: train-00011
description: 'generated: crossing, radar-only, conflict'
duration_s: 106.5
aircraft:
- id: uav1
  start:
    north_m: 216.16
    east_m: -1035.27
    alt_m: 237.18
    airspeed_mps: 18.903
    heading_deg: 101.794
  target:
    north_m: -314.76
    east_m: 1507.5
    alt_m: 237.18
  sensors:
  - radar
- id: uav2
  start:
    north_m: -998.5
    east_m: -1001.42
    alt_m: 226.56
    airspeed_mps: 29.554
    heading_deg: 46.616
  target:
    north_m: 1233.22
    east_m: 1359.91
    alt_m: 226.56
  sensors:
  - radar
