# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00100
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -364.76
    east_m: 955.73
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 290.889
  target:
    north_m: 713.13
    east_m: -1868.54
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00100.csv
  avoidance: false
  adsb_out: false
