# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00072
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -442.35
    east_m: -713.01
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 58.185
  target:
    north_m: 1054.37
    east_m: 1699.5
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00072.csv
  avoidance: false
  adsb_out: false
