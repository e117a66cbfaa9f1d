# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00002
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 70.48
    east_m: -1277.54
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 93.158
  target:
    north_m: -110.16
    east_m: 1996.96
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00002.csv
  avoidance: false
  adsb_out: true
