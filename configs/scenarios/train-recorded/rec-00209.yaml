# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00209
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1058.22
    east_m: -382.42
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 19.869
  target:
    north_m: 1880.95
    east_m: 679.73
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00209.csv
  avoidance: false
  adsb_out: true
