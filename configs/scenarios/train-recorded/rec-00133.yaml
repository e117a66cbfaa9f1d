# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00133
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 897.98
    east_m: 442.32
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 206.224
  target:
    north_m: -1794.15
    east_m: -883.75
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00133.csv
  avoidance: false
  adsb_out: true
