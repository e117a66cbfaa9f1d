# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00066
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 609.64
    east_m: -723.1
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 130.134
  target:
    north_m: -1289.15
    east_m: 1529.08
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00066.csv
  avoidance: false
  adsb_out: true
