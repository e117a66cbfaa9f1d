# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00134
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1032.59
    east_m: -86.49
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 175.212
  target:
    north_m: -1993.02
    east_m: 166.94
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00134.csv
  avoidance: false
  adsb_out: true
