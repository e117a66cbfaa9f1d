# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00167
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 364.66
    east_m: -1162.33
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 107.418
  target:
    north_m: -598.69
    east_m: 1908.29
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00167.csv
  avoidance: false
  adsb_out: true
