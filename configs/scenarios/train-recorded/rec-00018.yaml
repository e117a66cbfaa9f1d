# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00018
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -874.83
    east_m: 535.05
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 328.55
  target:
    north_m: 1706.19
    east_m: -1043.51
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00018.csv
  avoidance: false
  adsb_out: true
