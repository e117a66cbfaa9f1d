# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00180
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1125.86
    east_m: -267.8
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 166.62
  target:
    north_m: -1945.71
    east_m: 462.81
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00180.csv
  avoidance: false
  adsb_out: false
