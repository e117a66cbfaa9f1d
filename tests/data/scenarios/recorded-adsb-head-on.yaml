# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: recorded-adsb-head-on
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 127.87
    east_m: -1285.53
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 95.68
  target:
    north_m: -197.96
    east_m: 1990.18
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: recorded-adsb-head-on.csv
  avoidance: false
  adsb_out: true
