# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00067
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1089.58
    east_m: -320.0
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 163.633
  target:
    north_m: -1918.95
    east_m: 563.59
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00067.csv
  avoidance: false
  adsb_out: true
