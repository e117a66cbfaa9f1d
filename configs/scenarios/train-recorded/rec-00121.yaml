# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00121
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -765.52
    east_m: -690.54
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 42.052
  target:
    north_m: 1485.07
    east_m: 1339.61
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00121.csv
  avoidance: false
  adsb_out: false
