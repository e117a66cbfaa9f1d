# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00011
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -951.13
    east_m: 130.48
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 352.188
  target:
    north_m: 1981.44
    east_m: -271.83
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00011.csv
  avoidance: false
  adsb_out: true
