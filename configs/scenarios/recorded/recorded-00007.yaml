# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: recorded-00007
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 657.86
    east_m: -560.92
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 139.547
  target:
    north_m: -1521.89
    east_m: 1297.64
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: recorded-00007.csv
  avoidance: false
  adsb_out: true
