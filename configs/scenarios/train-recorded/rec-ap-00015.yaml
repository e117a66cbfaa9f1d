# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00015
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -981.48
    east_m: 682.25
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 325.196
  target:
    north_m: 1642.21
    east_m: -1141.55
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00015.csv
  avoidance: false
  adsb_out: true
