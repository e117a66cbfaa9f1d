# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00020
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1192.99
    east_m: -232.64
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 168.965
  target:
    north_m: -1963.02
    east_m: 382.8
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00020.csv
  avoidance: false
  adsb_out: true
