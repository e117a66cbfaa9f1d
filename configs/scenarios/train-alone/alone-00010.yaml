# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: alone-00010
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 73.08
    east_m: -1029.27
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 94.061
  target:
    north_m: -141.64
    east_m: 1994.98
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: alone-00010.csv
  avoidance: false
  adsb_out: true
