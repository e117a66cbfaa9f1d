# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: alone-00011
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -712.95
    east_m: 891.78
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 308.641
  target:
    north_m: 1248.88
    east_m: -1562.15
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: alone-00011.csv
  avoidance: false
  adsb_out: true
