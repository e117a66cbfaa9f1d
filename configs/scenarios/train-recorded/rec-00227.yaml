# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00227
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 551.02
    east_m: -1146.47
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 115.67
  target:
    north_m: -866.38
    east_m: 1802.61
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00227.csv
  avoidance: false
  adsb_out: true
