# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00026
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -955.34
    east_m: -358.91
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 20.591
  target:
    north_m: 1872.24
    east_m: 703.37
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00026.csv
  avoidance: false
  adsb_out: false
