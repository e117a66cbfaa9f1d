# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00238
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 810.39
    east_m: 888.81
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 227.642
  target:
    north_m: -1347.51
    east_m: -1477.91
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00238.csv
  avoidance: false
  adsb_out: false
