# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00165
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 299.95
    east_m: 1277.5
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 256.787
  target:
    north_m: -457.16
    east_m: -1947.05
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00165.csv
  avoidance: false
  adsb_out: false
