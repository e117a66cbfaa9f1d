# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00160
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 213.41
    east_m: -878.0
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 103.662
  target:
    north_m: -472.39
    east_m: 1943.41
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00160.csv
  avoidance: false
  adsb_out: true
