# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00151
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -93.54
    east_m: -1179.9
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 85.467
  target:
    north_m: 158.07
    east_m: 1993.74
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00151.csv
  avoidance: false
  adsb_out: false
