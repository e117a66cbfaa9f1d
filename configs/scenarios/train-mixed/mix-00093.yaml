format: fisra-scenario/1
name: mix-00093
description: 'generated: vertical, adsb vs avoids, conflict'
duration_s: 95.1
aircraft:
- id: uav1
  start:
    north_m: 922.4
    east_m: -289.43
    alt_m: 206.87
    airspeed_mps: 21.178
    heading_deg: 162.579
  target:
    north_m: -1889.99
    east_m: 593.04
    alt_m: 206.87
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -813.47
    east_m: 754.6
    alt_m: 124.65
    airspeed_mps: 25.705
    heading_deg: 323.125
  target:
    north_m: 1197.77
    east_m: -754.12
    alt_m: 280.23
  climb_max_mps: 1.834
  sensors:
  - adsb
  adsb_out: false
