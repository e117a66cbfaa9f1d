# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00050
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 696.72
    east_m: -573.46
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 140.543
  target:
    north_m: -1544.19
    east_m: 1271.01
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00050.csv
  avoidance: false
  adsb_out: false
