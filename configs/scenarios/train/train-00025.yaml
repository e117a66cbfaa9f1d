format: fisra-scenario/1
name: train-00025
description: 'generated: head-on, radar+adsb vs avoids, conflict'
duration_s: 89.4
aircraft:
- id: uav1
  start:
    north_m: 800.91
    east_m: 507.7
    alt_m: 131.35
    airspeed_mps: 24.214
    heading_deg: 212.371
  target:
    north_m: -1288.01
    east_m: -816.48
    alt_m: 131.35
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -635.79
    east_m: -501.15
    alt_m: 109.81
    airspeed_mps: 19.543
    heading_deg: 38.878
  target:
    north_m: 1195.71
    east_m: 975.51
    alt_m: 109.81
  sensors:
  - radar
  - adsb
  adsb_out: false
