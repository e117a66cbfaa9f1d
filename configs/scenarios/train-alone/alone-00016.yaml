# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: alone-00016
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 220.89
    east_m: -966.32
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 102.876
  target:
    north_m: -445.67
    east_m: 1949.71
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: alone-00016.csv
  avoidance: false
  adsb_out: true
