format: fisra-scenario/1
name: mix-00108
description: 'generated: vertical, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 91.9
aircraft:
- id: uav1
  start:
    north_m: -110.52
    east_m: -948.05
    alt_m: 221.98
    airspeed_mps: 24.583
    heading_deg: 83.351
  target:
    north_m: 120.12
    east_m: 1030.4
    alt_m: 221.98
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 306.54
    east_m: -1060.4
    alt_m: 376.96
    airspeed_mps: 24.263
    heading_deg: 107.507
  target:
    north_m: -549.77
    east_m: 1654.24
    alt_m: 103.05
  climb_max_mps: 2.973
  sensors:
  - radar
