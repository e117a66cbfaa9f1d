# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00176
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1081.55
    east_m: -699.38
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 147.111
  target:
    north_m: -1679.46
    east_m: 1086.01
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00176.csv
  avoidance: false
  adsb_out: false
