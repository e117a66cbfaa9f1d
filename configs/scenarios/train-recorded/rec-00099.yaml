# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00099
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 864.05
    east_m: -294.62
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 161.172
  target:
    north_m: -1892.98
    east_m: 645.46
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00099.csv
  avoidance: false
  adsb_out: true
