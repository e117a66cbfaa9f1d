# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00049
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -883.91
    east_m: -918.43
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 46.097
  target:
    north_m: 1386.87
    east_m: 1441.04
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00049.csv
  avoidance: false
  adsb_out: false
