# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00060
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1165.64
    east_m: 406.99
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 199.247
  target:
    north_m: -1888.21
    east_m: -659.28
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00060.csv
  avoidance: false
  adsb_out: true
