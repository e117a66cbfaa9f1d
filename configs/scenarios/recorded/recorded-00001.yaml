# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: recorded-00001
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 174.36
    east_m: -965.85
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 100.233
  target:
    north_m: -355.31
    east_m: 1968.19
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: recorded-00001.csv
  avoidance: false
  adsb_out: true
