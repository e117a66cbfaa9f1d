# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00126
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -4.06
    east_m: -838.88
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 89.723
  target:
    north_m: 9.67
    east_m: 1999.98
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00126.csv
  avoidance: false
  adsb_out: true
