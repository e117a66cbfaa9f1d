# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00145
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 944.11
    east_m: 479.63
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 206.932
  target:
    north_m: -1783.09
    east_m: -905.85
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00145.csv
  avoidance: false
  adsb_out: true
