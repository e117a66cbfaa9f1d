# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00195
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 107.31
    east_m: 1268.54
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 265.165
  target:
    north_m: -168.59
    east_m: -1992.88
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00195.csv
  avoidance: false
  adsb_out: false
