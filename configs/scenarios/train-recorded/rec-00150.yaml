# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00150
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -343.67
    east_m: 1188.71
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 286.125
  target:
    north_m: 555.47
    east_m: -1921.31
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00150.csv
  avoidance: false
  adsb_out: true
