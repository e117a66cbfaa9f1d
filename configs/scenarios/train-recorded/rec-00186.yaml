# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00186
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -425.57
    east_m: -791.75
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 61.742
  target:
    north_m: 946.89
    east_m: 1761.65
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00186.csv
  avoidance: false
  adsb_out: false
