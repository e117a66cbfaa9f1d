# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00207
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -487.21
    east_m: -939.03
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 62.578
  target:
    north_m: 921.09
    east_m: 1775.27
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00207.csv
  avoidance: false
  adsb_out: false
