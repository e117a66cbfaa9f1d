# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00110
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1065.47
    east_m: 263.78
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 193.905
  target:
    north_m: -1941.39
    east_m: -480.63
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00110.csv
  avoidance: false
  adsb_out: true
