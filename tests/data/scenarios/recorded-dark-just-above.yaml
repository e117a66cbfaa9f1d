# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: recorded-dark-just-above
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -74.8
    east_m: -964.28
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 85.565
  target:
    north_m: 154.67
    east_m: 1994.01
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: recorded-dark-just-above.csv
  avoidance: false
  adsb_out: false
