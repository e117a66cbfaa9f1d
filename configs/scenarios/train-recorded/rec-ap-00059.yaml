# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00059
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 701.07
    east_m: -546.61
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 142.057
  target:
    north_m: -1577.25
    east_m: 1229.75
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00059.csv
  avoidance: false
  adsb_out: true
