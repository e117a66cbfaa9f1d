# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: alone-00007
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 590.28
    east_m: -936.44
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 122.225
  target:
    north_m: -1066.5
    east_m: 1691.92
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: alone-00007.csv
  avoidance: false
  adsb_out: true
