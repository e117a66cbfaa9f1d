# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00203
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 467.74
    east_m: -1221.85
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 110.947
  target:
    north_m: -715.02
    east_m: 1867.82
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00203.csv
  avoidance: false
  adsb_out: true
