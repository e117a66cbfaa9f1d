# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00005
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 728.71
    east_m: 530.21
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 216.04
  target:
    north_m: -1617.22
    east_m: -1176.69
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00005.csv
  avoidance: false
  adsb_out: false
