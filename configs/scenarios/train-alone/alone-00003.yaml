# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: alone-00003
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -249.97
    east_m: 1175.26
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 282.007
  target:
    north_m: 416.08
    east_m: -1956.24
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: alone-00003.csv
  avoidance: false
  adsb_out: true
