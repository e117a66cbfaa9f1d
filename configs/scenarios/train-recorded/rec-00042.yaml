# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00042
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 868.35
    east_m: -653.55
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 143.033
  target:
    north_m: -1597.97
    east_m: 1202.7
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00042.csv
  avoidance: false
  adsb_out: true
