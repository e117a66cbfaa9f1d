format: fisra-scenario/1
name: mix-00020
description: 'generated: head-on, adsb vs avoids+adsb-out, conflict'
duration_s: 106.8
aircraft:
- id: uav1
  start:
    north_m: 560.86
    east_m: 1273.95
    alt_m: 248.02
    airspeed_mps: 27.539
    heading_deg: 246.238
  target:
    north_m: -705.02
    east_m: -1601.4
    alt_m: 248.02
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -648.61
    east_m: -897.13
    alt_m: 242.45
    airspeed_mps: 21.052
    heading_deg: 57.125
  target:
    north_m: 523.97
    east_m: 917.12
    alt_m: 242.45
  sensors:
  - radar
  - adsb
