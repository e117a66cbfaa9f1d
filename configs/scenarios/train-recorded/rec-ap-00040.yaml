# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00040
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 718.31
    east_m: -566.01
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 141.763
  target:
    north_m: -1570.91
    east_m: 1237.84
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00040.csv
  avoidance: false
  adsb_out: false
