format: fisra-scenario/1
name: mix-00080
description: 'generated: head-on, adsb vs avoids+adsb-out, conflict'
duration_s: 105.0
aircraft:
- id: uav1
  start:
    north_m: -686.01
    east_m: -746.62
    alt_m: 180.6
    airspeed_mps: 18.288
    heading_deg: 47.423
  target:
    north_m: 820.58
    east_m: 893.08
    alt_m: 180.6
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 685.83
    east_m: 783.52
    alt_m: 178.36
    airspeed_mps: 19.007
    heading_deg: 233.176
  target:
    north_m: -980.92
    east_m: -1442.52
    alt_m: 178.36
  sensors:
  - adsb
