# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00051
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 962.92
    east_m: -651.87
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 145.903
  target:
    north_m: -1656.18
    east_m: 1121.19
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00051.csv
  avoidance: false
  adsb_out: false
