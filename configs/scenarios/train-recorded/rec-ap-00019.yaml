# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00019
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -215.76
    east_m: 844.44
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 284.333
  target:
    north_m: 495.12
    east_m: -1937.75
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00019.csv
  avoidance: false
  adsb_out: true
