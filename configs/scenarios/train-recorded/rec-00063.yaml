# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00063
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -670.7
    east_m: -1119.19
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 59.067
  target:
    north_m: 1028.08
    east_m: 1715.54
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00063.csv
  avoidance: false
  adsb_out: false
