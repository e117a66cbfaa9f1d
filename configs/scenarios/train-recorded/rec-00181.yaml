# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00181
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 491.96
    east_m: -750.53
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 123.245
  target:
    north_m: -1096.43
    east_m: 1672.68
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00181.csv
  avoidance: false
  adsb_out: true
