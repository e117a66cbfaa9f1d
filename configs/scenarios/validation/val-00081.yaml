format: fisra-scenario/1
name: val-00081
description: 'generated: head-on, cooperative, conflict'
duration_s: 99.2
aircraft:
- id: uav1
  start:
    north_m: 1317.87
    east_m: 154.2
    alt_m: 186.64
    airspeed_mps: 29.185
    heading_deg: 186.674
  target:
    north_m: -1780.42
    east_m: -208.32
    alt_m: 186.64
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1051.78
    east_m: -242.52
    alt_m: 172.89
    airspeed_mps: 24.424
    heading_deg: 13.47
  target:
    north_m: 1104.69
    east_m: 273.99
    alt_m: 172.89
  sensors:
  - radar
  - adsb
