# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00122
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 748.28
    east_m: -593.44
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 141.583
  target:
    north_m: -1567.02
    east_m: 1242.76
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00122.csv
  avoidance: false
  adsb_out: false
