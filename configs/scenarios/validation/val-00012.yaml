format: fisra-scenario/1
name: val-00012
description: 'generated: vertical, radar+adsb vs dark, conflict'
duration_s: 86.3
aircraft:
- id: uav1
  start:
    north_m: 143.9
    east_m: 799.02
    alt_m: 203.54
    airspeed_mps: 21.626
    heading_deg: 259.791
  target:
    north_m: -253.42
    east_m: -1407.19
    alt_m: 203.54
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -810.57
    east_m: -677.27
    alt_m: 256.84
    airspeed_mps: 29.344
    heading_deg: 41.475
  target:
    north_m: 1054.91
    east_m: 971.72
    alt_m: 154.81
  climb_max_mps: 1.218
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
