# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00208
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -985.29
    east_m: 394.34
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 338.188
  target:
    north_m: 1856.81
    east_m: -743.14
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00208.csv
  avoidance: false
  adsb_out: false
