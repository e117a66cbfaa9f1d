# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00056
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1063.86
    east_m: -574.32
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 151.638
  target:
    north_m: -1759.93
    east_m: 950.08
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00056.csv
  avoidance: false
  adsb_out: false
