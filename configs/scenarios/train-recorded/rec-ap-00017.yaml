# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00017
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -289.3
    east_m: -830.76
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 70.8
  target:
    north_m: 657.72
    east_m: 1888.76
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00017.csv
  avoidance: false
  adsb_out: false
