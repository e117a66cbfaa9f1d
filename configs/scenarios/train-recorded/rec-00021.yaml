# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00021
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 696.82
    east_m: -573.59
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 140.54
  target:
    north_m: -1544.15
    east_m: 1271.07
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00021.csv
  avoidance: false
  adsb_out: true
