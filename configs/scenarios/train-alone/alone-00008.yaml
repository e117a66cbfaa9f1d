# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: alone-00008
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -460.98
    east_m: 1089.42
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 292.935
  target:
    north_m: 779.39
    east_m: -1841.89
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: alone-00008.csv
  avoidance: false
  adsb_out: true
