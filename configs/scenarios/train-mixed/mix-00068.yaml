format: fisra-scenario/1
name: mix-00068
description: 'generated: vertical, adsb vs avoids+adsb-out, conflict'
duration_s: 85.0
aircraft:
- id: uav1
  start:
    north_m: 815.35
    east_m: 58.67
    alt_m: 156.28
    airspeed_mps: 22.03
    heading_deg: 184.115
  target:
    north_m: -1650.38
    east_m: -118.75
    alt_m: 156.28
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 1025.67
    east_m: 456.14
    alt_m: 89.82
    airspeed_mps: 29.788
    heading_deg: 206.543
  target:
    north_m: -1297.65
    east_m: -704.41
    alt_m: 208.23
  climb_max_mps: 1.299
  sensors:
  - adsb
