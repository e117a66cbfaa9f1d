# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00068
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -165.74
    east_m: -958.86
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 80.193
  target:
    north_m: 340.65
    east_m: 1970.78
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00068.csv
  avoidance: false
  adsb_out: true
