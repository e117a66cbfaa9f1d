# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00078
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -922.64
    east_m: 394.34
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 336.858
  target:
    north_m: 1839.07
    east_m: -786.02
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00078.csv
  avoidance: false
  adsb_out: true
