# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00061
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -503.5
    east_m: -1168.3
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 66.685
  target:
    north_m: 791.56
    east_m: 1836.69
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00061.csv
  avoidance: false
  adsb_out: true
