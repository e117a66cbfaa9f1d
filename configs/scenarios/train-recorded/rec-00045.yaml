# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00045
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -166.96
    east_m: -1110.01
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 81.446
  target:
    north_m: 297.47
    east_m: 1977.75
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00045.csv
  avoidance: false
  adsb_out: true
