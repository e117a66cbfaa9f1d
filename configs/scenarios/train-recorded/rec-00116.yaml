# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00116
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 775.27
    east_m: 620.1
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 218.655
  target:
    north_m: -1561.85
    east_m: -1249.25
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00116.csv
  avoidance: false
  adsb_out: true
