# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00183
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -641.61
    east_m: -1137.16
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 60.567
  target:
    north_m: 982.8
    east_m: 1741.87
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00183.csv
  avoidance: false
  adsb_out: true
