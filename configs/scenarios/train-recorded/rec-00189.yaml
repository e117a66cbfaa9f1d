# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00189
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1179.37
    east_m: -213.1
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 169.758
  target:
    north_m: -1968.13
    east_m: 355.62
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00189.csv
  avoidance: false
  adsb_out: false
