# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00149
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 568.27
    east_m: -777.59
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 126.16
  target:
    north_m: -1180.08
    east_m: 1614.75
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00149.csv
  avoidance: false
  adsb_out: false
