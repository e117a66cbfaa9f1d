format: fisra-scenario/1
name: mix-00101
description: 'generated: crossing, radar vs avoids, conflict'
duration_s: 96.6
aircraft:
- id: uav1
  start:
    north_m: -848.53
    east_m: -332.51
    alt_m: 189.63
    airspeed_mps: 19.006
    heading_deg: 21.398
  target:
    north_m: 1593.87
    east_m: 624.58
    alt_m: 189.63
  sensors:
  - radar
- id: uav2
  start:
    north_m: 974.54
    east_m: -368.56
    alt_m: 211.93
    airspeed_mps: 23.271
    heading_deg: 160.919
  target:
    north_m: -1403.32
    east_m: 453.99
    alt_m: 211.93
  sensors:
  - radar
  - adsb
  adsb_out: false
