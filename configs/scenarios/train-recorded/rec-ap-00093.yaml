# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00093
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 80.89
    east_m: 1309.53
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 266.465
  target:
    north_m: -123.3
    east_m: -1996.2
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00093.csv
  avoidance: false
  adsb_out: true
