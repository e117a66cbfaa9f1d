# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00222
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -661.64
    east_m: 589.44
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 318.303
  target:
    north_m: 1493.35
    east_m: -1330.38
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00222.csv
  avoidance: false
  adsb_out: true
