# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00079
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 48.46
    east_m: 1128.24
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 267.54
  target:
    north_m: -85.83
    east_m: -1998.16
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00079.csv
  avoidance: false
  adsb_out: true
