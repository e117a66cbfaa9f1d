# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00211
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 649.66
    east_m: 1047.45
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 238.192
  target:
    north_m: -1054.16
    east_m: -1699.63
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00211.csv
  avoidance: false
  adsb_out: true
