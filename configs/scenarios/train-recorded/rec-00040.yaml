# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00040
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -488.65
    east_m: -867.05
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 60.595
  target:
    north_m: 981.95
    east_m: 1742.35
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00040.csv
  avoidance: false
  adsb_out: true
