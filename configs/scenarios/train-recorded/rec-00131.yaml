# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00131
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 105.77
    east_m: 1000.46
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 263.965
  target:
    north_m: -210.27
    east_m: -1988.92
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00131.csv
  avoidance: false
  adsb_out: true
