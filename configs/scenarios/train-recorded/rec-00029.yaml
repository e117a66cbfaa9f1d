# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00029
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 669.66
    east_m: 605.01
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 222.097
  target:
    north_m: -1484.03
    east_m: -1340.76
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00029.csv
  avoidance: false
  adsb_out: false
