# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00157
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 548.04
    east_m: 1116.24
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 243.85
  target:
    north_m: -881.44
    east_m: -1795.29
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00157.csv
  avoidance: false
  adsb_out: false
