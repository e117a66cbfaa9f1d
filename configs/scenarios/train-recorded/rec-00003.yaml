# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00003
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 843.48
    east_m: 547.22
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 212.974
  target:
    north_m: -1677.83
    east_m: -1088.53
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00003.csv
  avoidance: false
  adsb_out: true
