# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: alone-00019
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1237.02
    east_m: 345.82
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 344.381
  target:
    north_m: 1926.15
    east_m: -538.47
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: alone-00019.csv
  avoidance: false
  adsb_out: true
