# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00017
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 718.31
    east_m: 835.5
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 229.313
  target:
    north_m: -1303.85
    east_m: -1516.57
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00017.csv
  avoidance: false
  adsb_out: true
