# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00098
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -391.83
    east_m: -1210.77
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 72.067
  target:
    north_m: 615.8
    east_m: 1902.84
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00098.csv
  avoidance: false
  adsb_out: false
