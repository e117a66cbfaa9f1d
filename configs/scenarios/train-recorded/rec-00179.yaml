# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00179
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -51.35
    east_m: -1094.57
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 87.314
  target:
    north_m: 93.73
    east_m: 1997.8
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00179.csv
  avoidance: false
  adsb_out: true
