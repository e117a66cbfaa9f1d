# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00036
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -575.83
    east_m: -831.22
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 55.288
  target:
    north_m: 1138.91
    east_m: 1644.04
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00036.csv
  avoidance: false
  adsb_out: false
