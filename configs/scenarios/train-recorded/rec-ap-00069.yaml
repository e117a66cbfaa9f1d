# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00069
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -460.33
    east_m: 775.35
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 300.698
  target:
    north_m: 1021.02
    east_m: -1719.74
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00069.csv
  avoidance: false
  adsb_out: true
