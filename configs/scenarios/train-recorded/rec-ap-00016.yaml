# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00016
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 364.05
    east_m: 1004.62
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 250.081
  target:
    north_m: -681.39
    east_m: -1880.35
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00016.csv
  avoidance: false
  adsb_out: true
