# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00079
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -655.72
    east_m: 553.06
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 319.854
  target:
    north_m: 1528.82
    east_m: -1289.46
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00079.csv
  avoidance: false
  adsb_out: false
