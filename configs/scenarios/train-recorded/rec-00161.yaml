# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00161
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 382.7
    east_m: 914.5
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 247.292
  target:
    north_m: -772.08
    east_m: -1844.96
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00161.csv
  avoidance: false
  adsb_out: true
