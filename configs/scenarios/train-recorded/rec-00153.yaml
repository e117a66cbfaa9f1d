# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00153
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 796.04
    east_m: -335.38
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 157.154
  target:
    north_m: -1843.1
    east_m: 776.52
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00153.csv
  avoidance: false
  adsb_out: true
