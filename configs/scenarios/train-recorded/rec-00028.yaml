# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00028
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 866.22
    east_m: -907.78
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 133.658
  target:
    north_m: -1380.7
    east_m: 1446.95
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00028.csv
  avoidance: false
  adsb_out: true
