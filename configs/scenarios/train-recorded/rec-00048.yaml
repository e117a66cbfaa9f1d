# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00048
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1074.63
    east_m: -409.6
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 159.135
  target:
    north_m: -1868.85
    east_m: 712.33
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00048.csv
  avoidance: false
  adsb_out: true
