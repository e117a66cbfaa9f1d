# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00237
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 486.57
    east_m: 1177.7
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 247.552
  target:
    north_m: -763.7
    east_m: -1848.45
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00237.csv
  avoidance: false
  adsb_out: false
