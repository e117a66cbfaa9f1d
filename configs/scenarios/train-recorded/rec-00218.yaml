# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00218
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -541.23
    east_m: 866.63
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 301.985
  target:
    north_m: 1059.41
    east_m: -1696.37
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00218.csv
  avoidance: false
  adsb_out: false
