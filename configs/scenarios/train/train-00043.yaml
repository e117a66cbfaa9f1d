format: fisra-scenario/1
name: train-00043
description: 'generated: vertical, radar vs dark, conflict'
duration_s: 85.5
aircraft:
- id: uav1
  start:
    north_m: 888.14
    east_m: -181.69
    alt_m: 258.51
    airspeed_mps: 24.543
    heading_deg: 168.438
  target:
    north_m: -1647.87
    east_m: 337.12
    alt_m: 258.51
  sensors:
  - radar
- id: uav2
  start:
    north_m: 494.37
    east_m: 795.9
    alt_m: 348.51
    airspeed_mps: 23.564
    heading_deg: 242.16
  target:
    north_m: -474.21
    east_m: -1038.04
    alt_m: 181.19
  climb_max_mps: 1.933
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
