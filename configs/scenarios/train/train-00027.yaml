format: fisra-scenario/1
name: train-00027
description: 'generated: crossing, cooperative, conflict'
duration_s: 99.3
aircraft:
- id: uav1
  start:
    north_m: -1068.25
    east_m: 559.76
    alt_m: 141.05
    airspeed_mps: 28.271
    heading_deg: 332.346
  target:
    north_m: 1033.32
    east_m: -541.46
    alt_m: 141.05
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 458.68
    east_m: -931.18
    alt_m: 143.88
    airspeed_mps: 20.652
    heading_deg: 120.793
  target:
    north_m: -1039.71
    east_m: 1583.09
    alt_m: 143.88
  sensors:
  - radar
  - adsb
