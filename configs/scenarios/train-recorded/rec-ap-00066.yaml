# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00066
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 900.43
    east_m: -155.87
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 170.179
  target:
    north_m: -1970.69
    east_m: 341.14
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00066.csv
  avoidance: false
  adsb_out: false
