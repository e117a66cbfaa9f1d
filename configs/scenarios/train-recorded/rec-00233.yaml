# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00233
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -904.03
    east_m: -520.54
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 29.933
  target:
    north_m: 1733.21
    east_m: 997.98
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00233.csv
  avoidance: false
  adsb_out: true
