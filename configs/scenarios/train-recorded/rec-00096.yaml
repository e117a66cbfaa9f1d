# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00096
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 140.25
    east_m: -930.42
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 98.572
  target:
    north_m: -298.1
    east_m: 1977.66
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00096.csv
  avoidance: false
  adsb_out: false
