# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00182
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 956.75
    east_m: -30.66
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 178.165
  target:
    north_m: -1998.97
    east_m: 64.05
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00182.csv
  avoidance: false
  adsb_out: false
