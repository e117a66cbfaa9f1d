# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00038
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1162.1
    east_m: 35.92
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 358.229
  target:
    north_m: 1999.05
    east_m: -61.8
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00038.csv
  avoidance: false
  adsb_out: false
