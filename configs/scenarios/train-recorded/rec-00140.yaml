# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00140
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 351.62
    east_m: 886.33
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 248.361
  target:
    north_m: -737.52
    east_m: -1859.05
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00140.csv
  avoidance: false
  adsb_out: false
