format: fisra-scenario/1
name: train-00003
description: 'generated: converging, noncooperative, conflict'
duration_s: 106.0
aircraft:
- id: uav1
  start:
    north_m: 548.77
    east_m: 950.31
    alt_m: 210.13
    airspeed_mps: 20.299
    heading_deg: 240.577
  target:
    north_m: -876.41
    east_m: -1576.62
    alt_m: 210.13
  sensors:
  - radar
- id: uav2
  start:
    north_m: -1050.9
    east_m: 1004.18
    alt_m: 212.18
    airspeed_mps: 28.335
    heading_deg: 316.178
  target:
    north_m: 1333.35
    east_m: -1284.01
    alt_m: 212.18
  sensors:
  - radar
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: -800.55
    east_m: -1024.58
    alt_m: 186.73
    airspeed_mps: 25.749
    heading_deg: 52.608
  target:
    north_m: 1033.34
    east_m: 1374.76
    alt_m: 186.73
  sensors:
  - radar
  avoidance: false
  adsb_out: false
- id: uav4
  start:
    north_m: 1131.35
    east_m: -626.55
    alt_m: 192.98
    airspeed_mps: 25.672
    heading_deg: 150.943
  target:
    north_m: -1588.57
    east_m: 884.69
    alt_m: 192.98
  sensors:
  - radar
  avoidance: false
  adsb_out: false
