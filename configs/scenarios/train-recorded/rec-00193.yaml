# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00193
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 676.5
    east_m: 766.01
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 228.551
  target:
    north_m: -1323.91
    east_m: -1499.08
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00193.csv
  avoidance: false
  adsb_out: false
