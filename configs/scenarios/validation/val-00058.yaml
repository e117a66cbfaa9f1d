format: fisra-scenario/1
name: val-00058
description: 'generated: converging, cooperative, conflict'
duration_s: 102.2
aircraft:
- id: uav1
  start:
    north_m: 208.82
    east_m: -980.02
    alt_m: 196.71
    airspeed_mps: 19.323
    heading_deg: 101.864
  target:
    north_m: -319.03
    east_m: 1532.65
    alt_m: 196.71
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1326.57
    east_m: 127.57
    alt_m: 170.9
    airspeed_mps: 28.997
    heading_deg: 185.6
  target:
    north_m: -1659.63
    east_m: -165.21
    alt_m: 170.9
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: -95.18
    east_m: 1162.02
    alt_m: 175.4
    airspeed_mps: 23.729
    heading_deg: 274.89
  target:
    north_m: 159.69
    east_m: -1817.19
    alt_m: 175.4
  sensors:
  - radar
  - adsb
- id: uav4
  start:
    north_m: -1023.09
    east_m: -209.07
    alt_m: 194.48
    airspeed_mps: 20.595
    heading_deg: 11.539
  target:
    north_m: 1086.21
    east_m: 221.58
    alt_m: 194.48
  sensors:
  - radar
  - adsb
