# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00224
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 878.76
    east_m: 726.07
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 219.565
  target:
    north_m: -1541.8
    east_m: -1273.91
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00224.csv
  avoidance: false
  adsb_out: false
