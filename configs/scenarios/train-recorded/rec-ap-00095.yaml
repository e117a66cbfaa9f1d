# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00095
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1071.82
    east_m: -304.04
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 15.837
  target:
    north_m: 1924.08
    east_m: 545.8
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00095.csv
  avoidance: false
  adsb_out: false
