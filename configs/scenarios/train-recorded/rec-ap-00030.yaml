# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00030
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -979.09
    east_m: 727.97
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 323.369
  target:
    north_m: 1604.99
    east_m: -1193.32
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00030.csv
  avoidance: false
  adsb_out: false
