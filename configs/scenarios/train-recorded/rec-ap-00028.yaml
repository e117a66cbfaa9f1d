# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00028
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 592.02
    east_m: -1046.18
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 119.505
  target:
    north_m: -984.99
    east_m: 1740.63
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00028.csv
  avoidance: false
  adsb_out: true
