# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00069
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1229.97
    east_m: -94.03
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 4.371
  target:
    north_m: 1994.18
    east_m: 152.45
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00069.csv
  avoidance: false
  adsb_out: true
