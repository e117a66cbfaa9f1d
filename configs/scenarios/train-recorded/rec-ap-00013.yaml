# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00013
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -695.03
    east_m: -563.26
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 39.022
  target:
    north_m: 1553.81
    east_m: 1259.23
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00013.csv
  avoidance: false
  adsb_out: false
