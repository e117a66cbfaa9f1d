# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00046
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -712.54
    east_m: -734.14
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 45.856
  target:
    north_m: 1392.94
    east_m: 1435.17
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00046.csv
  avoidance: false
  adsb_out: true
