# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00085
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 820.94
    east_m: 652.06
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 218.459
  target:
    north_m: -1566.1
    east_m: -1243.92
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00085.csv
  avoidance: false
  adsb_out: true
