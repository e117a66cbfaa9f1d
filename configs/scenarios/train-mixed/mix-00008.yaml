format: fisra-scenario/1
name: mix-00008
description: 'generated: vertical, adsb vs avoids+adsb-out, conflict'
duration_s: 100.4
aircraft:
- id: uav1
  start:
    north_m: 380.82
    east_m: -859.13
    alt_m: 196.02
    airspeed_mps: 18.01
    heading_deg: 113.906
  target:
    north_m: -542.13
    east_m: 1223.05
    alt_m: 196.02
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -989.34
    east_m: 215.75
    alt_m: 298.43
    airspeed_mps: 21.097
    heading_deg: 349.857
  target:
    north_m: 1680.98
    east_m: -261.95
    alt_m: 143.05
  climb_max_mps: 1.324
  sensors:
  - radar
  - adsb
