# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00054
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 127.11
    east_m: -962.48
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 97.523
  target:
    north_m: -261.86
    east_m: 1982.78
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00054.csv
  avoidance: false
  adsb_out: false
