# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00093
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1105.47
    east_m: 488.32
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 336.168
  target:
    north_m: 1829.46
    east_m: -808.12
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00093.csv
  avoidance: false
  adsb_out: false
