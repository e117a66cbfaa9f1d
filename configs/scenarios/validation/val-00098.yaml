format: fisra-scenario/1
name: val-00098
description: 'generated: head-on, radar+adsb vs dark, conflict'
duration_s: 88.0
aircraft:
- id: uav1
  start:
    north_m: 874.43
    east_m: -69.65
    alt_m: 256.7
    airspeed_mps: 22.166
    heading_deg: 175.446
  target:
    north_m: -1786.35
    east_m: 142.29
    alt_m: 256.7
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -778.33
    east_m: 99.79
    alt_m: 278.23
    airspeed_mps: 18.923
    heading_deg: 356.225
  target:
    north_m: 1975.76
    east_m: -81.93
    alt_m: 278.23
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
