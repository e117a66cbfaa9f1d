# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00068
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -574.77
    east_m: -1061.26
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 61.56
  target:
    north_m: 952.46
    east_m: 1758.64
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00068.csv
  avoidance: false
  adsb_out: false
