# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: alone-00006
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -989.95
    east_m: -162.97
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 9.348
  target:
    north_m: 1973.44
    east_m: 324.87
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: alone-00006.csv
  avoidance: false
  adsb_out: true
