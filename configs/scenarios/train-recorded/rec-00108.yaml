# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00108
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 219.7
    east_m: -922.37
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 103.398
  target:
    north_m: -463.41
    east_m: 1945.57
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00108.csv
  avoidance: false
  adsb_out: false
