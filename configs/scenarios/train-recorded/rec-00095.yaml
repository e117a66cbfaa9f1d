# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00095
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 179.41
    east_m: -872.14
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 101.624
  target:
    north_m: -402.99
    east_m: 1958.98
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00095.csv
  avoidance: false
  adsb_out: true
