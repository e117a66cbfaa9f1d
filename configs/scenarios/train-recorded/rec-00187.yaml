# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00187
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1074.93
    east_m: -564.05
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 152.313
  target:
    north_m: -1770.99
    east_m: 929.29
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00187.csv
  avoidance: false
  adsb_out: true
