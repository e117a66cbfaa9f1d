# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00037
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -777.61
    east_m: -706.54
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 42.259
  target:
    north_m: 1480.24
    east_m: 1344.95
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00037.csv
  avoidance: false
  adsb_out: false
