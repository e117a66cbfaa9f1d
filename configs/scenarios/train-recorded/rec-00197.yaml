# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00197
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -932.55
    east_m: -475.49
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 27.016
  target:
    north_m: 1781.75
    east_m: 908.49
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00197.csv
  avoidance: false
  adsb_out: true
