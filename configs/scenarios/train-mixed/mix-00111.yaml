format: fisra-scenario/1
name: mix-00111
description: 'generated: crossing, radar+adsb vs dark, conflict'
duration_s: 95.2
aircraft:
- id: uav1
  start:
    north_m: 223.15
    east_m: 1035.65
    alt_m: 140.27
    airspeed_mps: 23.612
    heading_deg: 257.84
  target:
    north_m: -413.96
    east_m: -1921.19
    alt_m: 140.27
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 833.1
    east_m: 197.46
    alt_m: 137.85
    airspeed_mps: 19.835
    heading_deg: 194.751
  target:
    north_m: -1053.45
    east_m: -299.26
    alt_m: 137.85
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
