# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00030
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -592.85
    east_m: -1098.49
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 61.644
  target:
    north_m: 949.89
    east_m: 1760.03
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00030.csv
  avoidance: false
  adsb_out: false
