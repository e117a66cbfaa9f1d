# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00210
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1249.52
    east_m: -29.15
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 178.664
  target:
    north_m: -1999.46
    east_m: 46.64
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00210.csv
  avoidance: false
  adsb_out: true
