format: fisra-scenario/1
name: train-00022
description: 'generated: head-on, cooperative, conflict'
duration_s: 95.7
aircraft:
- id: uav1
  start:
    north_m: 640.68
    east_m: -1114.51
    alt_m: 139.6
    airspeed_mps: 29.339
    heading_deg: 119.893
  target:
    north_m: -986.54
    east_m: 1716.15
    alt_m: 139.6
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -413.71
    east_m: 1062.09
    alt_m: 149.17
    airspeed_mps: 27.749
    heading_deg: 297.116
  target:
    north_m: 647.5
    east_m: -1010.26
    alt_m: 149.17
  sensors:
  - radar
  - adsb
