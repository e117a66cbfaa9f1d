# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00055
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 917.35
    east_m: 796.48
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 220.966
  target:
    north_m: -1510.2
    east_m: -1311.22
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00055.csv
  avoidance: false
  adsb_out: false
