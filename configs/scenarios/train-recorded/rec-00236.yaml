# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00236
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 324.75
    east_m: 1193.34
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 254.777
  target:
    north_m: -525.16
    east_m: -1929.82
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00236.csv
  avoidance: false
  adsb_out: true
