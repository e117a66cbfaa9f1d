# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00059
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -391.39
    east_m: 1010.02
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 291.182
  target:
    north_m: 722.66
    east_m: -1864.88
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00059.csv
  avoidance: false
  adsb_out: true
