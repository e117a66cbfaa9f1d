# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00083
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -55.12
    east_m: 864.06
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 273.65
  target:
    north_m: 127.33
    east_m: -1995.94
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00083.csv
  avoidance: false
  adsb_out: true
