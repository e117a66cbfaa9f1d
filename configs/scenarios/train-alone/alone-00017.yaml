# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: alone-00017
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 451.12
    east_m: 713.18
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 237.685
  target:
    north_m: -1069.16
    east_m: -1690.24
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: alone-00017.csv
  avoidance: false
  adsb_out: true
