# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: alone-00005
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 471.1
    east_m: -713.57
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 123.433
  target:
    north_m: -1101.92
    east_m: 1669.06
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: alone-00005.csv
  avoidance: false
  adsb_out: true
