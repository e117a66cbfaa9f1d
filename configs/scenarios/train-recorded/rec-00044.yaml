# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00044
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1099.13
    east_m: 212.9
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 190.962
  target:
    north_m: -1963.51
    east_m: -380.32
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00044.csv
  avoidance: false
  adsb_out: true
