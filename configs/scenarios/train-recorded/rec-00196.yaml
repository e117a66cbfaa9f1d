# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00196
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 985.28
    east_m: -158.74
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 170.848
  target:
    north_m: -1974.54
    east_m: 318.12
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00196.csv
  avoidance: false
  adsb_out: true
