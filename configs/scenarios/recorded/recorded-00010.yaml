# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: recorded-00010
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -780.62
    east_m: -848.38
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 47.382
  target:
    north_m: 1354.22
    east_m: 1471.76
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: recorded-00010.csv
  avoidance: false
  adsb_out: true
