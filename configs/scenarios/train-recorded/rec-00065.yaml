# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00065
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -398.77
    east_m: 876.39
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 294.466
  target:
    north_m: 828.31
    east_m: -1820.41
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00065.csv
  avoidance: false
  adsb_out: false
