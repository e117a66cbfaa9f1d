# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00089
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -49.97
    east_m: -1184.79
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 87.585
  target:
    north_m: 84.28
    east_m: 1998.22
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00089.csv
  avoidance: false
  adsb_out: false
