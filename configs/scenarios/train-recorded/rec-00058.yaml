# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00058
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 710.94
    east_m: -733.85
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 134.092
  target:
    north_m: -1391.61
    east_m: 1436.46
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00058.csv
  avoidance: false
  adsb_out: false
