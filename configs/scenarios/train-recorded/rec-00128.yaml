# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00128
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 812.51
    east_m: 240.47
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 196.487
  target:
    north_m: -1917.77
    east_m: -567.59
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00128.csv
  avoidance: false
  adsb_out: false
