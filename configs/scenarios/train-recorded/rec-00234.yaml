# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00234
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -527.43
    east_m: -1034.5
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 62.986
  target:
    north_m: 908.43
    east_m: 1781.79
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00234.csv
  avoidance: false
  adsb_out: false
