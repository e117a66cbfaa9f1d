# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00052
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 340.96
    east_m: -1197.63
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 105.891
  target:
    north_m: -547.63
    east_m: 1923.57
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00052.csv
  avoidance: false
  adsb_out: true
