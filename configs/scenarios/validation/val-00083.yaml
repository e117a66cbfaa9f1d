format: fisra-scenario/1
name: val-00083
description: 'generated: converging, adsb vs adsb-out/dark, conflict'
duration_s: 101.9
aircraft:
- id: uav1
  start:
    north_m: -1118.21
    east_m: -400.84
    alt_m: 143.85
    airspeed_mps: 24.243
    heading_deg: 20.339
  target:
    north_m: 1773.44
    east_m: 671.06
    alt_m: 143.85
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 144.35
    east_m: -948.88
    alt_m: 132.15
    airspeed_mps: 18.235
    heading_deg: 98.826
  target:
    north_m: -292.79
    east_m: 1866.59
    alt_m: 132.15
  sensors:
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: 1062.94
    east_m: 162.16
    alt_m: 154.9
    airspeed_mps: 21.945
    heading_deg: 190.212
  target:
    north_m: -1415.01
    east_m: -284.23
    alt_m: 154.9
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav4
  start:
    north_m: -407.78
    east_m: 1060.5
    alt_m: 152.28
    airspeed_mps: 23.167
    heading_deg: 291.033
  target:
    north_m: 640.84
    east_m: -1666.57
    alt_m: 152.28
  sensors:
  - radar
  - adsb
  avoidance: false
