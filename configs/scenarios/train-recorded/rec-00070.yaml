# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00070
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -258.4
    east_m: -1267.81
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 78.48
  target:
    north_m: 399.42
    east_m: 1959.71
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00070.csv
  avoidance: false
  adsb_out: false
