# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00072
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -990.47
    east_m: 698.81
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 324.796
  target:
    north_m: 1634.21
    east_m: -1152.98
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00072.csv
  avoidance: false
  adsb_out: false
