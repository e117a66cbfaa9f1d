# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: alone-00004
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1030.49
    east_m: -527.88
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 27.124
  target:
    north_m: 1780.04
    east_m: 911.85
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: alone-00004.csv
  avoidance: false
  adsb_out: true
