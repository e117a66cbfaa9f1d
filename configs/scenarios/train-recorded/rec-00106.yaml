# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00106
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 938.31
    east_m: 599.94
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 212.594
  target:
    north_m: -1685.02
    east_m: -1077.37
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00106.csv
  avoidance: false
  adsb_out: false
