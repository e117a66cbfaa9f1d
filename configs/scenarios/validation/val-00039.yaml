format: fisra-scenario/1
name: val-00039
description: 'generated: head-on, radar+adsb vs dark, conflict'
duration_s: 90.4
aircraft:
- id: uav1
  start:
    north_m: 200.44
    east_m: -1113.61
    alt_m: 278.52
    airspeed_mps: 29.58
    heading_deg: 100.203
  target:
    north_m: -255.74
    east_m: 1420.87
    alt_m: 278.52
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -196.94
    east_m: 1115.09
    alt_m: 296.41
    airspeed_mps: 29.489
    heading_deg: 282.282
  target:
    north_m: 357.16
    east_m: -1430.02
    alt_m: 296.41
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
