format: fisra-scenario/1
name: alone-gen-00005
description: 'generated: converging, radar+adsb vs adsb-out/avoids+adsb-out, conflict'
duration_s: 102.1
aircraft:
- id: uav1
  start:
    north_m: -1267.05
    east_m: -117.29
    alt_m: 133.44
    airspeed_mps: 27.531
    heading_deg: 3.677
  target:
    north_m: 1475.65
    east_m: 58.99
    alt_m: 133.44
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 39.62
    east_m: -937.73
    alt_m: 132.98
    airspeed_mps: 18.256
    heading_deg: 92.498
  target:
    north_m: -62.36
    east_m: 1399.56
    alt_m: 132.98
  sensors:
  - radar
- id: uav3
  start:
    north_m: 1002.93
    east_m: -107.85
    alt_m: 150.4
    airspeed_mps: 19.16
    heading_deg: 175.163
  target:
    north_m: -1871.65
    east_m: 135.39
    alt_m: 150.4
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav4
  start:
    north_m: -32.94
    east_m: 991.68
    alt_m: 136.65
    airspeed_mps: 20.07
    heading_deg: 271.974
  target:
    north_m: 51.94
    east_m: -1471.17
    alt_m: 136.65
  sensors:
  - radar
  - adsb
  avoidance: false
