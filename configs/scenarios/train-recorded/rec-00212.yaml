# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00212
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 949.03
    east_m: 653.67
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 214.558
  target:
    north_m: -1647.1
    east_m: -1134.49
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00212.csv
  avoidance: false
  adsb_out: false
