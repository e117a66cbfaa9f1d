# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00231
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -609.94
    east_m: -1002.75
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 58.689
  target:
    north_m: 1039.36
    east_m: 1708.72
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00231.csv
  avoidance: false
  adsb_out: false
