format: fisra-scenario/1
name: mix-00039
description: 'generated: converging, radar+adsb vs adsb-out/avoids+adsb-out/dark, conflict'
duration_s: 85.8
aircraft:
- id: uav1
  start:
    north_m: 341.03
    east_m: -817.07
    alt_m: 231.49
    airspeed_mps: 24.714
    heading_deg: 112.345
  target:
    north_m: -499.08
    east_m: 1226.76
    alt_m: 231.49
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 677.4
    east_m: 315.71
    alt_m: 243.79
    airspeed_mps: 19.155
    heading_deg: 204.973
  target:
    north_m: -1311.25
    east_m: -610.48
    alt_m: 243.79
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: -273.04
    east_m: 680.34
    alt_m: 222.06
    airspeed_mps: 18.663
    heading_deg: 291.779
  target:
    north_m: 557.98
    east_m: -1399.55
    alt_m: 222.06
  sensors:
  - radar
- id: uav4
  start:
    north_m: -961.8
    east_m: -383.34
    alt_m: 224.05
    airspeed_mps: 28.753
    heading_deg: 21.722
  target:
    north_m: 1461.1
    east_m: 581.93
    alt_m: 224.05
  sensors:
  - adsb
  avoidance: false
