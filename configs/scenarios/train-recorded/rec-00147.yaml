# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00147
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 562.49
    east_m: -851.73
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 123.441
  target:
    north_m: -1102.16
    east_m: 1668.9
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00147.csv
  avoidance: false
  adsb_out: true
