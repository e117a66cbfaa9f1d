# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00199
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 669.85
    east_m: -908.11
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 126.414
  target:
    north_m: -1187.22
    east_m: 1609.5
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00199.csv
  avoidance: false
  adsb_out: true
