# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00075
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 702.98
    east_m: 697.01
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 224.755
  target:
    north_m: -1420.24
    east_m: -1408.16
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00075.csv
  avoidance: false
  adsb_out: false
