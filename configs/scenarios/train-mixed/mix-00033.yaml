format: fisra-scenario/1
name: mix-00033
description: 'generated: vertical, adsb vs avoids, conflict'
duration_s: 107.1
aircraft:
- id: uav1
  start:
    north_m: 382.3
    east_m: 964.98
    alt_m: 140.17
    airspeed_mps: 18.086
    heading_deg: 248.388
  target:
    north_m: -374.81
    east_m: -946.08
    alt_m: 140.17
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -30.96
    east_m: 1207.28
    alt_m: 274.06
    airspeed_mps: 23.936
    heading_deg: 271.472
  target:
    north_m: 33.28
    east_m: -1291.71
    alt_m: 67.1
  climb_max_mps: 1.827
  sensors:
  - radar
  - adsb
  adsb_out: false
