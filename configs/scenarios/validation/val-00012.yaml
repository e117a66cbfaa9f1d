format: fisra-scenario/1
name: val-00012
description: 'generated: vertical, cooperative, conflict'
duration_s: 103.4
aircraft:
- id: uav1
  start:
    north_m: 1292.77
    east_m: 566.24
    alt_m: 261.15
    airspeed_mps: 29.554
    heading_deg: 203.654
  target:
    north_m: -1582.67
    east_m: -693.21
    alt_m: 261.15
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -787.61
    east_m: 625.12
    alt_m: 82.4
    airspeed_mps: 18.168
    heading_deg: 322.209
  target:
    north_m: 1509.27
    east_m: -1155.97
    alt_m: 364.29
  climb_max_mps: 2.579
  sensors:
  - radar
  - adsb
