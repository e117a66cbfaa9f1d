# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00219
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 238.96
    east_m: 882.64
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 254.851
  target:
    north_m: -522.65
    east_m: -1930.5
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00219.csv
  avoidance: false
  adsb_out: false
