# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00204
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -917.13
    east_m: 595.62
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 326.999
  target:
    north_m: 1677.32
    east_m: -1089.31
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00204.csv
  avoidance: false
  adsb_out: true
