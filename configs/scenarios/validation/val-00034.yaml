format: fisra-scenario/1
name: val-00034
description: 'generated: crossing, cooperative, conflict'
duration_s: 105.6
aircraft:
- id: uav1
  start:
    north_m: -1314.11
    east_m: 357.73
    alt_m: 196.71
    airspeed_mps: 28.096
    heading_deg: 344.772
  target:
    north_m: 1467.52
    east_m: -399.49
    alt_m: 196.71
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -4.16
    east_m: 1165.13
    alt_m: 173.22
    airspeed_mps: 26.306
    heading_deg: 273.194
  target:
    north_m: 130.05
    east_m: -1240.2
    alt_m: 173.22
  sensors:
  - radar
  - adsb
