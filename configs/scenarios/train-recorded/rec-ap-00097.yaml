# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00097
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1000.76
    east_m: 282.94
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 344.213
  target:
    north_m: 1924.56
    east_m: -544.12
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00097.csv
  avoidance: false
  adsb_out: false
