# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00001
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 808.79
    east_m: 215.62
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 194.928
  target:
    north_m: -1932.5
    east_m: -515.2
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00001.csv
  avoidance: false
  adsb_out: false
