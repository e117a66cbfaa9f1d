# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00205
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -203.58
    east_m: 1282.88
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 279.017
  target:
    north_m: 313.45
    east_m: -1975.28
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00205.csv
  avoidance: false
  adsb_out: true
