# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00097
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -265.92
    east_m: -1143.88
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 76.913
  target:
    north_m: 452.87
    east_m: 1948.05
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00097.csv
  avoidance: false
  adsb_out: false
