# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00175
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 247.06
    east_m: 1021.22
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 256.4
  target:
    north_m: -470.28
    east_m: -1943.92
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00175.csv
  avoidance: false
  adsb_out: true
