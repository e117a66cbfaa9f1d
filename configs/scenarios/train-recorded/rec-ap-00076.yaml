# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00076
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 665.44
    east_m: -971.99
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 124.396
  target:
    north_m: -1129.82
    east_m: 1650.3
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00076.csv
  avoidance: false
  adsb_out: false
