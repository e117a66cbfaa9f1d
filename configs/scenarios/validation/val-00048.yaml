format: fisra-scenario/1
name: val-00048
description: 'generated: crossing, adsb-only, conflict'
duration_s: 96.3
aircraft:
- id: uav1
  start:
    north_m: -384.48
    east_m: -1040.35
    alt_m: 207.97
    airspeed_mps: 25.092
    heading_deg: 69.717
  target:
    north_m: 584.78
    east_m: 1582.33
    alt_m: 207.97
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 954.97
    east_m: 140.7
    alt_m: 218.03
    airspeed_mps: 19.595
    heading_deg: 192.766
  target:
    north_m: -1572.11
    east_m: -431.87
    alt_m: 218.03
  sensors:
  - adsb
