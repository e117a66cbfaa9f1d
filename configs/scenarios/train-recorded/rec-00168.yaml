# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00168
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 300.03
    east_m: 1208.31
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 256.055
  target:
    north_m: -481.97
    east_m: -1941.06
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00168.csv
  avoidance: false
  adsb_out: false
