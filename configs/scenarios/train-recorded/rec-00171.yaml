# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00171
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1036.15
    east_m: -689.95
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 33.659
  target:
    north_m: 1664.71
    east_m: 1108.49
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00171.csv
  avoidance: false
  adsb_out: false
