# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00045
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -758.09
    east_m: 654.1
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 319.211
  target:
    north_m: 1514.25
    east_m: -1306.54
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00045.csv
  avoidance: false
  adsb_out: false
