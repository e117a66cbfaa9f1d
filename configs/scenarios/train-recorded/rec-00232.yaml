# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00232
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 231.38
    east_m: -924.75
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 104.047
  target:
    north_m: -485.45
    east_m: 1940.19
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00232.csv
  avoidance: false
  adsb_out: true
