# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00004
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -839.93
    east_m: -483.41
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 29.922
  target:
    north_m: 1733.41
    east_m: 997.64
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00004.csv
  avoidance: false
  adsb_out: true
