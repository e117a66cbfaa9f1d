# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00056
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 516.93
    east_m: 770.36
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 236.138
  target:
    north_m: -1114.4
    east_m: -1660.76
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00056.csv
  avoidance: false
  adsb_out: true
