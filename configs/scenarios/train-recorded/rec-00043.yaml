# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00043
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 212.52
    east_m: 1037.93
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 258.428
  target:
    north_m: -401.19
    east_m: -1959.35
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00043.csv
  avoidance: false
  adsb_out: true
