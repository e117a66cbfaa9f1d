# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: recorded-00008
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 883.47
    east_m: 685.79
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 217.82
  target:
    north_m: -1579.88
    east_m: -1226.37
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: recorded-00008.csv
  avoidance: false
  adsb_out: true
