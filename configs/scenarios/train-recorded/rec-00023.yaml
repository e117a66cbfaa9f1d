# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00023
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1150.47
    east_m: 133.44
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 186.616
  target:
    north_m: -1986.68
    east_m: -230.42
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00023.csv
  avoidance: false
  adsb_out: false
