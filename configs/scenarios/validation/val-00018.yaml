format: fisra-scenario/1
name: val-00018
description: 'generated: crossing, radar vs dark, conflict'
duration_s: 105.7
aircraft:
- id: uav1
  start:
    north_m: 982.32
    east_m: 301.57
    alt_m: 251.86
    airspeed_mps: 18.308
    heading_deg: 197.066
  target:
    north_m: -1347.07
    east_m: -413.55
    alt_m: 251.86
  sensors:
  - radar
- id: uav2
  start:
    north_m: -127.24
    east_m: -980.65
    alt_m: 248.98
    airspeed_mps: 19.03
    heading_deg: 86.867
  target:
    north_m: -9.29
    east_m: 1174.28
    alt_m: 248.98
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
