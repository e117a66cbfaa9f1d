# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00077
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1044.94
    east_m: -211.1
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 168.579
  target:
    north_m: -1960.4
    east_m: 396.03
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00077.csv
  avoidance: false
  adsb_out: true
