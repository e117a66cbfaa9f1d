format: fisra-scenario/1
name: val-00052
description: 'generated: vertical, radar vs avoids+adsb-out, conflict'
duration_s: 95.9
aircraft:
- id: uav1
  start:
    north_m: -501.84
    east_m: 1019.44
    alt_m: 277.79
    airspeed_mps: 26.357
    heading_deg: 296.21
  target:
    north_m: 692.78
    east_m: -1407.31
    alt_m: 277.79
  sensors:
  - radar
- id: uav2
  start:
    north_m: -319.56
    east_m: -825.96
    alt_m: 99.65
    airspeed_mps: 18.046
    heading_deg: 70.646
  target:
    north_m: 439.32
    east_m: 1334.56
    alt_m: 393.83
  climb_max_mps: 2.901
  sensors:
  - radar
