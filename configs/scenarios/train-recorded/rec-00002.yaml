# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00002
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -440.26
    east_m: 987.68
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 294.025
  target:
    north_m: 814.27
    east_m: -1826.73
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00002.csv
  avoidance: false
  adsb_out: false
