# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00015
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -811.46
    east_m: -1032.87
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 51.846
  target:
    north_m: 1235.57
    east_m: 1572.7
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00015.csv
  avoidance: false
  adsb_out: true
