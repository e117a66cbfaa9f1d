# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00092
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -16.3
    east_m: 1178.93
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 270.792
  target:
    north_m: 27.64
    east_m: -1999.81
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00092.csv
  avoidance: false
  adsb_out: false
