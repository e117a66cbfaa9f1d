# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00174
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1020.52
    east_m: 521.48
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 207.067
  target:
    north_m: -1780.95
    east_m: -910.05
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00174.csv
  avoidance: false
  adsb_out: false
