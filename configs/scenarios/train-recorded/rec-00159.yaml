# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00159
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 719.05
    east_m: 1051.95
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 235.646
  target:
    north_m: -1128.62
    east_m: -1651.13
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00159.csv
  avoidance: false
  adsb_out: false
