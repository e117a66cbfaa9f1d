# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00021
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1099.19
    east_m: -491.54
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 155.907
  target:
    north_m: -1825.76
    east_m: 816.45
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00021.csv
  avoidance: false
  adsb_out: true
