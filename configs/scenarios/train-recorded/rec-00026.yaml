# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00026
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 38.99
    east_m: 1165.67
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 268.084
  target:
    north_m: -66.86
    east_m: -1998.88
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00026.csv
  avoidance: false
  adsb_out: false
