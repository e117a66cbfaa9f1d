# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00172
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 935.47
    east_m: 256.31
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 195.323
  target:
    north_m: -1928.91
    east_m: -528.51
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00172.csv
  avoidance: false
  adsb_out: false
