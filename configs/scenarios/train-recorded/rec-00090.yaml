# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00090
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1014.86
    east_m: 441.53
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 203.512
  target:
    north_m: -1833.95
    east_m: -797.89
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00090.csv
  avoidance: false
  adsb_out: true
