# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00080
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1026.58
    east_m: 613.38
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 329.142
  target:
    north_m: 1716.88
    east_m: -1025.83
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00080.csv
  avoidance: false
  adsb_out: false
