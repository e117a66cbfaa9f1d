# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00215
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1145.23
    east_m: 231.95
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 348.551
  target:
    north_m: 1960.2
    east_m: -397.01
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00215.csv
  avoidance: false
  adsb_out: true
