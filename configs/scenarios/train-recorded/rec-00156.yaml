# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00156
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -80.23
    east_m: -1033.95
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 85.563
  target:
    north_m: 154.72
    east_m: 1994.01
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00156.csv
  avoidance: false
  adsb_out: true
