# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00083
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 855.35
    east_m: 66.93
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 184.475
  target:
    north_m: -1993.9
    east_m: -156.03
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00083.csv
  avoidance: false
  adsb_out: true
