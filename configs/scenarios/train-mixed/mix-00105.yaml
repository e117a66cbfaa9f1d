format: fisra-scenario/1
name: mix-00105
description: 'generated: head-on, adsb vs avoids, conflict'
duration_s: 91.3
aircraft:
- id: uav1
  start:
    north_m: -890.99
    east_m: -373.42
    alt_m: 120.86
    airspeed_mps: 24.211
    heading_deg: 22.739
  target:
    north_m: 1269.48
    east_m: 532.04
    alt_m: 120.86
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 999.92
    east_m: 505.44
    alt_m: 130.25
    airspeed_mps: 29.212
    heading_deg: 207.331
  target:
    north_m: -1173.31
    east_m: -617.72
    alt_m: 130.25
  sensors:
  - radar
  - adsb
  adsb_out: false
