# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00200
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -851.22
    east_m: -443.41
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 27.515
  target:
    north_m: 1773.77
    east_m: 923.97
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00200.csv
  avoidance: false
  adsb_out: true
