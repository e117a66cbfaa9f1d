format: fisra-scenario/1
name: mix-00109
description: 'generated: converging, radar+adsb vs adsb-out/avoids/avoids+adsb-out, conflict'
duration_s: 98.2
aircraft:
- id: uav1
  start:
    north_m: -168.44
    east_m: 1157.89
    alt_m: 243.04
    airspeed_mps: 25.968
    heading_deg: 278.138
  target:
    north_m: 230.23
    east_m: -1629.94
    alt_m: 243.04
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -1024.05
    east_m: 7.13
    alt_m: 223.34
    airspeed_mps: 23.174
    heading_deg: 359.643
  target:
    north_m: 1717.97
    east_m: -9.97
    alt_m: 223.34
  sensors:
  - adsb
  adsb_out: false
- id: uav3
  start:
    north_m: -156.17
    east_m: -1153.86
    alt_m: 234.83
    airspeed_mps: 25.438
    heading_deg: 82.416
  target:
    north_m: 232.88
    east_m: 1768.29
    alt_m: 234.83
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav4
  start:
    north_m: 1306.05
    east_m: -116.11
    alt_m: 223.59
    airspeed_mps: 29.232
    heading_deg: 174.769
  target:
    north_m: -1500.54
    east_m: 140.86
    alt_m: 223.59
  sensors:
  - adsb
