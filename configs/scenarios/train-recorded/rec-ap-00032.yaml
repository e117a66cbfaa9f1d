# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00032
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -847.31
    east_m: -857.21
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 45.333
  target:
    north_m: 1405.98
    east_m: 1422.4
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00032.csv
  avoidance: false
  adsb_out: false
