# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00054
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -768.68
    east_m: 617.17
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 321.239
  target:
    north_m: 1559.53
    east_m: -1252.15
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00054.csv
  avoidance: false
  adsb_out: false
