# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00226
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -828.84
    east_m: 523.38
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 327.73
  target:
    north_m: 1691.07
    east_m: -1067.83
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00226.csv
  avoidance: false
  adsb_out: true
