# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00013
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 408.88
    east_m: 1077.55
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 249.22
  target:
    north_m: -709.55
    east_m: -1869.91
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00013.csv
  avoidance: false
  adsb_out: false
