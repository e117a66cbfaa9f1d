# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00039
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1029.45
    east_m: 212.33
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 348.346
  target:
    north_m: 1958.77
    east_m: -404.0
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00039.csv
  avoidance: false
  adsb_out: false
