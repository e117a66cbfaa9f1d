# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00166
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -756.47
    east_m: 395.06
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 332.425
  target:
    north_m: 1772.8
    east_m: -925.83
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00166.csv
  avoidance: false
  adsb_out: true
