# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00058
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -80.09
    east_m: 1104.59
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 274.147
  target:
    north_m: 144.63
    east_m: -1994.76
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00058.csv
  avoidance: false
  adsb_out: true
