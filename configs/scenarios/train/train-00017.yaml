format: fisra-scenario/1
name: train-00017
description: 'generated: converging, noncooperative, conflict'
duration_s: 103.9
aircraft:
- id: uav1
  start:
    north_m: -1311.7
    east_m: -430.09
    alt_m: 132.73
    airspeed_mps: 29.6
    heading_deg: 18.091
  target:
    north_m: 1386.46
    east_m: 451.35
    alt_m: 132.73
  sensors:
  - radar
- id: uav2
  start:
    north_m: 1007.14
    east_m: -689.75
    alt_m: 127.03
    airspeed_mps: 24.726
    heading_deg: 145.849
  target:
    north_m: -1338.16
    east_m: 901.19
    alt_m: 127.03
  sensors:
  - radar
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: 379.09
    east_m: 1190.1
    alt_m: 143.87
    airspeed_mps: 25.786
    heading_deg: 252.385
  target:
    north_m: -479.01
    east_m: -1512.56
    alt_m: 143.87
  sensors:
  - radar
  avoidance: false
  adsb_out: false
