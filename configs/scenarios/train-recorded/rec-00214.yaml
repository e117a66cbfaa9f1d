# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00214
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -817.99
    east_m: -601.06
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 36.308
  target:
    north_m: 1611.68
    east_m: 1184.26
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00214.csv
  avoidance: false
  adsb_out: false
