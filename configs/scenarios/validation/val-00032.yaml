format: fisra-scenario/1
name: val-00032
description: 'generated: head-on, adsb-only, conflict'
duration_s: 102.7
aircraft:
- id: uav1
  start:
    north_m: 413.05
    east_m: -1015.12
    alt_m: 242.97
    airspeed_mps: 21.456
    heading_deg: 112.141
  target:
    north_m: -743.16
    east_m: 1826.42
    alt_m: 242.97
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -320.12
    east_m: 1151.09
    alt_m: 222.76
    airspeed_mps: 26.309
    heading_deg: 288.658
  target:
    north_m: 411.61
    east_m: -1015.88
    alt_m: 222.76
  sensors:
  - adsb
