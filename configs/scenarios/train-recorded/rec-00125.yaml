# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00125
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1254.86
    east_m: -383.19
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 16.981
  target:
    north_m: 1912.8
    east_m: 584.11
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00125.csv
  avoidance: false
  adsb_out: false
