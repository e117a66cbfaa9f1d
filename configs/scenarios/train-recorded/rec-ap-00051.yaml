# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00051
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 79.78
    east_m: -1114.85
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 94.093
  target:
    north_m: -142.75
    east_m: 1994.9
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00051.csv
  avoidance: false
  adsb_out: true
