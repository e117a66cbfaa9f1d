# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00018
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1029.25
    east_m: -42.59
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 2.37
  target:
    north_m: 1998.29
    east_m: 82.69
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00018.csv
  avoidance: false
  adsb_out: false
