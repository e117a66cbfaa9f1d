# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00049
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 317.76
    east_m: -828.58
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 110.982
  target:
    north_m: -716.15
    east_m: 1867.39
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00049.csv
  avoidance: false
  adsb_out: false
