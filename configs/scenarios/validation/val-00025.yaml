format: fisra-scenario/1
name: val-00025
description: 'generated: head-on, adsb vs avoids+adsb-out, conflict'
duration_s: 90.1
aircraft:
- id: uav1
  start:
    north_m: -204.11
    east_m: 997.16
    alt_m: 268.67
    airspeed_mps: 26.032
    heading_deg: 281.568
  target:
    north_m: 300.05
    east_m: -1465.84
    alt_m: 268.67
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 178.44
    east_m: -858.45
    alt_m: 281.59
    airspeed_mps: 22.155
    heading_deg: 106.941
  target:
    north_m: -441.07
    east_m: 1175.35
    alt_m: 281.59
  sensors:
  - radar
  - adsb
