# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00144
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1126.24
    east_m: 34.68
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 358.236
  target:
    north_m: 1999.05
    east_m: -61.56
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00144.csv
  avoidance: false
  adsb_out: true
