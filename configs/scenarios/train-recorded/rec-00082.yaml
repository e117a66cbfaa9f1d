# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00082
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -537.09
    east_m: 1176.88
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 294.531
  target:
    north_m: 830.36
    east_m: -1819.48
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00082.csv
  avoidance: false
  adsb_out: false
