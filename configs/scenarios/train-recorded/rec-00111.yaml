# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00111
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1108.1
    east_m: 94.47
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 184.873
  target:
    north_m: -1992.77
    east_m: -169.89
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00111.csv
  avoidance: false
  adsb_out: false
