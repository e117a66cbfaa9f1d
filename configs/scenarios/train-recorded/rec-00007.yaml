# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00007
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -842.65
    east_m: -183.08
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 12.258
  target:
    north_m: 1954.4
    east_m: 424.63
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00007.csv
  avoidance: false
  adsb_out: false
