# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00067
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -252.97
    east_m: 813.05
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 287.283
  target:
    north_m: 594.17
    east_m: -1909.7
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00067.csv
  avoidance: false
  adsb_out: true
